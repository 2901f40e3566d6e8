# awk -f compare.awk REF NEW: every column of REF (matched by header name) must be in NEW
# with the same rows; numbers agree to 1e-12 relative or 1e-14 absolute, words exactly.
# Prints one line per mismatch (at most 5) and "ok N" or "bad N" at the end.
function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
function absv(v) { return v < 0 ? -v : v }
FNR == 1 && FILENAME == ARGV[1] { for (i = 1; i <= NF; i++) rname[i] = $i; rn = NF; next }
FNR == 1 && FILENAME == ARGV[2] { for (i = 1; i <= NF; i++) ncol[$i] = i; next }
FILENAME == ARGV[1] { nr++; for (i = 1; i <= NF; i++) ref[nr, i] = $i; next }
{
  mr++
  for (i = 1; i <= rn; i++) {
    if (!(rname[i] in ncol)) { if (!miss[i]++) { bad++; if (bad <= 5) print "missing column " rname[i] }; continue }
    a = ref[mr, i]; b = $(ncol[rname[i]]); n++
    if (isnum(a) && isnum(b)) { d = absv(a - b); s = absv(a) > absv(b) ? absv(a) : absv(b); ok = (d <= 1e-12 * s || d <= 1e-14) }
    else ok = (a == b)
    if (!ok) { bad++; if (bad <= 5) print "row " mr " column " rname[i] ": reference " a ", now " b }
  }
}
END { if (mr != nr || n == 0) { bad++; print "rows: reference " nr ", now " mr }; print (bad ? "bad " : "ok ") n }
