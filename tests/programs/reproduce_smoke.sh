# scripts/reproduce.sh table-s1 at --scale smoke (N = 64, 2 samples, 3 pressures: the pipeline,
# not the physics): every run ends converged, the analysis prints a row per pressure, the
# declared fit range with both local slopes, every Table S1 quantity with a bootstrap error, and
# writes its CSV and PNG; a second call reruns nothing (the summaries exist); bad targets and
# scales are refused naming the value.
. "$(dirname "$0")/lib.sh"
repro="$(cd "$(dirname "$0")/../.." && pwd)/scripts/reproduce.sh"
export BIN REPRODUCE_OUT=$WORK/out JAMPACK_BOOTSTRAP=50
bash "$repro" table-s1 --scale smoke --jobs 2 > first.txt 2> first.err
check "reproduce.sh table-s1 --scale smoke exit" $? "v == 0"
dir=$WORK/out/smoke/table-s1
check "runs that ended converged" "$(grep -l '^status: converged' "$dir"/*.txt | wc -l)" "v == 6"
check "table rows (one per pressure)" "$(grep -c '^| 0.0*1 |\|^| 0.1 |' "$dir/table_s1.md")" "v == 3"
check "fit range line" "$(grep -c '^declared range: P in \[0.001, 0.1\]' "$dir/table_s1.md")" "v == 1"
for q in P_0 'phi_c^P' sigma_0 'phi_c^sigma' mu_0 beta 'sigma_0/P_0' P_Y sigma_Y; do  # | q | ours | error | converted | paper |
  check "Table S1 row $q has a value, an error and the paper's value" \
    "$(grep -c "^| $q | [-0-9.e]* | [0-9.e-]* | [^|]* | [0-9.e-]* |$" "$dir/table_s1.md")" "v == 1"
done
[ -s "$dir/table_s1.png" ] && [ -s "$dir/table_s1.csv" ] && echo "ok: PNG and CSV written" || { echo "FAIL: no PNG or CSV"; failures=$((failures + 1)); }
before=$(stat -c %Y "$dir"/cp_N64_P1e-3_s1.txt)
bash "$repro" table-s1 --scale smoke > second.txt 2>&1
check "second call: the summary of a finished run untouched" "$(stat -c %Y "$dir"/cp_N64_P1e-3_s1.txt)" "v == $before"
# fig4 at the smoke scale (PD N = 128 random starts, 2 samples, 4 packing fractions): below both
# packings' phi_j (0.646, 0.651) the rescaled starts are unjammed and at 0.62 stay so (P_Y = 0);
# above it they start isotropically jammed, with P_init rising with phi; every figure written
bash "$repro" fig4 --scale smoke --jobs 2 > f4.txt 2> f4.err
check "reproduce.sh fig4 --scale smoke exit" $? "v == 0"
f4=$WORK/out/smoke/fig4
check "fig4 runs that ended converged" "$(grep -l '^status: converged' "$f4"/scan/*.txt | wc -l)" "v == 8"
check "fig4 table rows" "$(grep -c '^| 0\.[67][0-9]* | 2 |' "$f4/fig4.md")" "v == 4"
check "fig4 0.620 unjammed throughout, P_Y = 0" "$(grep -c '^| 0.620 | 2 | UJ | 0 +- 0 | - | 0 +- 0 |' "$f4/fig4.md")" "v == 1"
check "fig4 0.680 and 0.700 isotropically jammed" "$(grep -c '^| 0.[67][08]0 | 2 | IJ |' "$f4/fig4.md")" "v == 2"
check "fig4 P_init rises with phi above phi_j" \
  "$(awk -F, 'NR > 1 && $3 == "IJ" {p[++n] = $4} END {print (n == 2 && p[2] > p[1] && p[1] > 0)}' "$f4/fig4.csv")" "v == 1"
for png in fig4 fig4_s1 fig4_s6_s8 fig4_s11 fig4_fig1d; do  # fig4_s3.png only where a run shear-jams
  [ -s "$f4/$png.png" ] && echo "ok: $png.png written" || { echo "FAIL: no $png.png"; failures=$((failures + 1)); }
done
expect_fail "target 'fig9' is not one of" - bash "$repro" fig9
expect_fail "--scale is 'huge'" - bash "$repro" table-s1 --scale huge
expect_fail "--jobs is '0'" - bash "$repro" table-s1 --jobs 0
finish
