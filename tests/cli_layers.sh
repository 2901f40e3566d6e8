#!/bin/sh
# The layers of docs/library.md as a ratchet (scripts/layers.py): the number of upward uses
# (a layer calling a function only a layer above it defines) and of circles between .c files
# may only fall.  Measured on main: 24 upward uses (issue "one house"); 17 once the theory
# columns of the spatial DSMC moved to src/compare; 2 once the collision models supply rates and
# the HCS and transport layers solve them; circles 2 -> 1 when the binary result (D0, Finish) left
# assemble.c for result.c, 0 when -table_digits moved from app.c to table.c.  Lower the limits when
# the redesign removes more.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
MAX_UP=2 MAX_CIRCLES=0
out=$(python3 scripts/layers.py --max $MAX_UP 2>&1); rc=$?
n=$(echo "$out" | sed -n 's/^layers: \([0-9]*\) upward uses, \([0-9]*\) circles.*/\1 \2/p')
up=${n% *}; circ=${n#* }
if [ $rc -eq 0 ] && [ -n "$up" ] && [ "$up" -le $MAX_UP ]; then ok "layers: $up upward uses (at most $MAX_UP)"; else bad "layers: $(echo "$out" | tr '\n' ';')"; fi
if [ -n "$circ" ] && [ "$circ" -le $MAX_CIRCLES ]; then ok "layers: $circ circles between .c files (at most $MAX_CIRCLES)"; else bad "layers: circles '$circ': $(echo "$out" | grep circle | tr '\n' ';')"; fi
# no DSMC file uses the theory layers above it (they stand side by side)
echo "$out" | grep -Eq '^upward dsmc -> (transport|spectrum)' && bad "layers: the DSMC uses transport or spectrum: $(echo "$out" | grep '^upward dsmc' | tr '\n' ';')" || ok "layers: the DSMC uses neither transport nor spectrum"
# the checker itself: a planted upward call and a circle are counted
mkdir -p "$tmp/t/src/core" "$tmp/t/src/hcs" "$tmp/t/src/app"
printf 'PetscErrorCode ImmixCoreThing(void)\n{\n  return ImmixHCSThing();\n}\n' > "$tmp/t/src/core/a.c"
printf 'PetscErrorCode ImmixHCSThing(void)\n{\n  return ImmixCoreThing();\n}\n' > "$tmp/t/src/hcs/b.c"
fake=$(cd "$tmp/t" && python3 "$OLDPWD/scripts/layers.py" --max 0 2>&1); frc=$?
case "$fake" in *"layers: 1 upward uses, 1 circles"*) [ $frc -ne 0 ] && ok "layers checker counts a planted upward call (core -> hcs) and circle, exit $frc" || bad "layers checker: exit 0 above --max";; *) bad "layers checker: $fake";; esac
finish cli_layers
