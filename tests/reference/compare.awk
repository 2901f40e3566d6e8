# awk [-v q=P] -f compare.awk REF NEW: every column of REF (matched by header name) must be in
# NEW with the same rows; numbers agree to 1e-12 relative or 1e-14 absolute, words exactly.
# q = P (REF and NEW printed with P significant digits, P < 17): the tables cannot resolve
# 1e-12 relative, so two values also agree when they differ by at most one unit in their
# P-th digit (values closer than 1e-12 can round to neighbouring P-digit numbers; the factor
# 1.01 absorbs the binary rounding of the decimal difference).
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
    if (isnum(a) && isnum(b)) {
      d = absv(a - b); s = absv(a) > absv(b) ? absv(a) : absv(b); ok = (d <= 1e-12 * s || d <= 1e-14)
      if (!ok && q > 0 && s > 0) ok = (d <= 1.01 * 10 ^ (int(log(s) / log(10) + (s >= 1 ? 0 : -1)) - q + 1))
    }
    else ok = (a == b)
    if (!ok) { bad++; if (bad <= 5) print "row " mr " column " rname[i] ": reference " a ", now " b }
  }
}
END { if (mr != nr || n == 0) { bad++; print "rows: reference " nr ", now " mr }; print (bad ? "bad " : "ok ") n }
