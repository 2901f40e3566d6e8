# Rows of an immix table (comments removed) with a finite value above 1e8 in a result
# column while every status column says "ok": printed (tests/cli_poles.sh, tests/fuzz.sh).
# State columns (mu x1 alpha* d m_i x_i sigma_i k N), pole_dist, cond_*, res_* are not results.
BEGIN { FS = "\t"; n = 0 }
NR == 1 { for (i = 1; i <= NF; i++) { h[i] = $i; if ($i ~ /status$/) st[i] = 1
            skip[i] = ($i ~ /^(mu|x1|alpha[0-9_]*|d|m_[0-9]+|x_[0-9]+|sigma_[0-9]+|k|N|pole_dist|cond_.*|res_.*|mu_minus|mu_plus|collisions_per_second)$/) }
          next }
{ ok = 0; for (i in st) { ok = 1; break }
  for (i in st) if ($i != "ok") ok = 0
  if (!ok) next
  for (i = 1; i <= NF; i++) if (!skip[i] && $i ~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ && ($i + 0 > 1e8 || $i + 0 < -1e8)) { print "unflagged " h[i] " = " $i " in line " NR; n++; break } }
END { exit n > 0 }
