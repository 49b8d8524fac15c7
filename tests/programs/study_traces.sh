# The study programs of docs/performance.md, run as their commands there: trace-annealing writes
# one row a minimization (the compression, then 280 steps a cycle) whose evals_below, the
# evaluation at which E/N first fell below --note-below, never exceeds the step's evaluations and
# is set on every step that ends below it; trace-relaxation --output writes the relaxed state,
# which relaxes again in one evaluation (the round trip keeps it to the bit).
. "$(dirname "$0")/lib.sh"

"$BIN/jampack-jam" --dim 3 --sizes bd --N 64 --samples 1 --seed 1 --quiet --output j.data > j.txt || { echo "jam failed"; exit 1; }
phi=$(awk '/^phi_J_mean:/ {print $2 + 0.01}' j.txt)
"$BIN/trace-annealing" --input j.data --phi "$phi" --cycles 1 --csv t.csv > t.txt || { echo "trace-annealing failed"; cat t.txt; exit 1; }
check "cycle rows" "$(grep -c '^cycle,' t.csv)" "v == 280"
check "cycle_evals is the sum of the cycle rows" \
  "$(awk -F, -v s="$(value_of cycle_evals t.txt)" 'NR > 1 && $1 == "cycle" {t += $5} END {print t - s}' t.csv)" "v == 0"
check "rows with evals_below above their evals" "$(awk -F, 'NR > 1 && $12 > $5' t.csv | wc -l)" "v == 0"
check "rows ending below 1e-20 without evals_below" "$(awk -F, 'NR > 1 && $7 < 1e-20 && $12 < 0' t.csv | wc -l)" "v == 0"
check "rows ending below 1e-20 (the packing unjams at times)" "$(awk -F, 'NR > 1 && $7 < 1e-20' t.csv | wc -l)" "v > 0"
expect_fail "--note-below is -1" - "$BIN/trace-annealing" --input j.data --phi "$phi" --note-below -1 --csv bad.csv

"$BIN/jampack-generate" --dim 3 --sizes bd --N 128 --phi 0.70 --seed 2 --output p.data > /dev/null || { echo "generate failed"; exit 1; }
"$BIN/trace-relaxation" --input p.data --dgamma 1e-3 --ftol 1e-10 --output mid.data --csv a.csv --quiet > a.txt || { echo "trace-relaxation failed"; exit 1; }
check "first relaxation" "$(value_of status a.txt)" 'v == "converged"'
"$BIN/trace-relaxation" --input mid.data --dgamma 0 --ftol 1e-10 --csv b.csv --quiet > b.txt || { echo "trace-relaxation from --output failed"; exit 1; }
check "evaluations to relax the written state again" "$(value_of force_evals b.txt)" "v == 1"
finish
