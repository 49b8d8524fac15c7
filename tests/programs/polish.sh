# jampack-polish, the polish route of docs/stability.md (b): a packing relaxed in double, polished
# by Newton in long double and quad to each scalar's floor in a few evaluations; the file it
# writes holds the polished packing (measured again at the same residual); a tolerance below the
# scalar's floor is refused before any work, and nothing is written.
. "$(dirname "$0")/lib.sh"

"$BIN/jampack-shear" --sizes bd --N 256 --phi 0.70 --seed 4 --gamma-max 0 --quiet --output relaxed.data > relax.txt \
  || { echo "relaxation failed"; exit 1; }
check "double relaxation" "$(value_of max_force relax.txt)" "v < 1e-14"

precisions="long-double:1e-17"
"$BIN/jampack-polish" --help | grep -q "long-double | quad" && precisions="$precisions quad:1e-28"
for pt in $precisions; do
  p=${pt%%:*} t=${pt##*:}
  "$BIN/jampack-polish" --input relaxed.data --precision $p --quiet --output "polished_$p.data" > "polish_$p.txt" \
    || { echo "polish $p failed"; cat "polish_$p.txt"; exit 1; }
  [ "$(value_of status "polish_$p.txt")" = converged ] && echo "ok: $p converged" || { echo "FAIL: $p status"; failures=$((failures + 1)); }
  check "$p: start seen in $p is the double minimum" "$(value_of max_force_start "polish_$p.txt")" "v > 1e-18 && v < 1e-14"
  check "$p: max force at the default tolerance" "$(value_of max_force "polish_$p.txt")" "v < $t"
  check "$p: Newton's evaluations" "$(value_of force_evals "polish_$p.txt")" "v <= 4"
  check "$p: no FIRE fallback" "$(value_of fallbacks "polish_$p.txt")" "v == 0"
  "$BIN/jampack-measure" --input "polished_$p.data" --precision $p > "measure_$p.txt" || { echo "measure $p failed"; exit 1; }
  check "$p: the written packing, measured again" "$(value_of max_force "measure_$p.txt")" "v < 2 * $t"
done

# below the floor: refused with the floor named, and no file
expect_fail "below the round-off floor" nothing.data \
  "$BIN/jampack-polish" --input relaxed.data --precision double --ftol 1e-20 --output nothing.data
expect_fail "ftol" nothing.data "$BIN/jampack-polish" --input relaxed.data --ftol -1 --output nothing.data
finish
