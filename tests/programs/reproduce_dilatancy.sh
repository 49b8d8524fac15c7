# scripts/reproduce.sh fig2-pd at --scale smoke (PD N = 400 swap packings at phi_g 0.55 and 0.57, short
# ladders and the cheaper final cycle of the search,
# 2 samples, 3 pressures, gamma to 0.05: the pipeline and the constant-pressure start, not the
# steady states): every run ends converged and holds its pressure; enthalpy minimization at
# P > 0 compresses each packing above its own phi_j, the more the higher P; the analysis prints a
# row per phi_g and P and writes its CSV and PNG; a bad ENSEMBLE is refused naming the value.
. "$(dirname "$0")/lib.sh"
root="$(cd "$(dirname "$0")/../.." && pwd)"
export BIN REPRODUCE_OUT=$WORK/out JAMPACK_BOOTSTRAP=50
bash "$root/scripts/reproduce.sh" fig2-pd --scale smoke --jobs 2 > f2.txt 2> f2.err
check "reproduce.sh fig2-pd --scale smoke exit" $? "v == 0"
dir=$WORK/out/smoke/fig2-pd
check "packings jammed (2 phi_g x 2 seeds)" "$(grep -l '^status: converged' "$dir"/prep/*.txt | wc -l)" "v == 4"
check "constant-pressure runs that ended converged" "$(grep -l '^status: converged' "$dir"/scan_phig*/cp_*.txt | wc -l)" "v == 12"
check "runs whose window pressure is off P by more than 1e-4 relative" \
  "$(for f in "$dir"/scan_phig*/cp_*.txt; do p=${f##*_P}; p=${p%_s*}; awk -v p="$p" '/^window_pressure:/ {d = $2 / p - 1; if (d < 0) d = -d; print (d > 1e-4)}' "$f"; done | grep -c 1)" "v == 0"
check "table rows (one per phi_g and P)" "$(grep -c '^| 0\.5[57] | 0\.6[0-9]* (2) | 0\.[0-9]* | 2 |' "$dir/fig2_pd.md")" "v == 6"
check "rows whose start at P is not denser than the packing's phi_j" \
  "$(awk -F, 'NR > 1 && !($6 > $1) {n++} END {print n + 0}' "$dir/fig2_pd.csv")" "v == 0"
check "steps in P at which the start density does not rise with P" \
  "$(awk -F, 'NR > 1 {if ($2 == g && !($6 > last)) n++; g = $2; last = $6} END {print n + 0}' "$dir/fig2_pd.csv")" "v == 0"
[ -s "$dir/fig2_pd.png" ] && echo "ok: PNG written" || { echo "FAIL: no fig2_pd.png"; failures=$((failures + 1)); }
expect_fail "ENSEMBLE is 'enthalpy'" - env ENSEMBLE=enthalpy bash "$root/scripts/reproduce/rescale_scan.sh" "$WORK/bad" 1e-3 "$dir"/prep/*_s1.data
finish
