#!/usr/bin/env bash
# The extreme cases of docs/stability.md (issue 14, item 4) that are runs rather than tests
# (the degenerate geometry and the size ratio 1:10 are tests: tests/scene/degenerate_geometry.test.cpp):
#   1. near jamming: scripts/near_jamming.sh (P = 1e-4 ... 1e-12, three scalars, two potentials);
#   2. soft contacts: the jamming search with EOS to 0.70 of one N = 500 start, harmonic against
#      Hertzian (the issue's case: `jampack-jam --potential hertzian --N 500 --seed 5 --eos-to 0.70`);
#   3. highly compressed: phi = 0.95 from a random start (overlaps of 20%), each scalar, both potentials;
#   4. large strain: AQS of N = 128 to gamma = 100 in steps of 0.01 (the tilt flips 100 times);
#   5. tiny strain: the shear modulus from linear response against AQS steps of 1e-8 (N = 2000).
# Each program prints key: value lines; this script keeps them under the output folder.
#
#   scripts/extreme_cases.sh [build dir] [output dir] [cases...]   (default: 1 2 3 4 5)
set -uo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/extreme}
shift 2 2>/dev/null || true
CASES=${*:-1 2 3 4 5}
mkdir -p "$OUT"
timed() { /usr/bin/time -f "wall_s_total: %e" "$@"; }
for c in $CASES; do
  case $c in
    1) scripts/near_jamming.sh "${BIN%/bin}" "$OUT/near_jamming" ;;
    2) for pot in harmonic hertzian; do
         timed "$BIN/jampack-jam" --potential $pot --N 500 --seed 5 --eos-to 0.70 > "$OUT/search_$pot.txt" 2> "$OUT/search_$pot.err"
         grep -E "phi_J_mean|force_evals|^status" "$OUT/search_$pot.txt"; tail -n 1 "$OUT/search_$pot.err"
       done ;;
    3) for pt in double:1e-14 long-double:1e-17 quad:1e-28; do
         p=${pt%%:*} t=${pt##*:}
         for pot in harmonic hertzian; do
           "$BIN/jampack-shear" --N 500 --phi 0.95 --seed 1 --gamma-max 0 --potential $pot --precision $p --ftol $t --quiet \
             > "$OUT/phi095_${pot}_$p.txt" 2>&1
           echo "phi 0.95 $pot $p: $(grep -E '^(status|max_force|force_evals|pressure|Z_NR|wall_s):' "$OUT/phi095_${pot}_$p.txt" | tr '\n' ' ')"
         done
       done ;;
    4) "$BIN/jampack-shear" --N 128 --phi 0.66 --seed 3 --gamma-max 100 --dgamma 0.01 --quiet --csv "$OUT/gamma100.csv" \
         > "$OUT/gamma100.txt" 2>&1
       grep -E "^(status|steps|max_force|force_evals|wall_s):" "$OUT/gamma100.txt"
       python3 - "$OUT/gamma100.csv" <<'EOF'
import csv, statistics as st, sys
rows = list(csv.DictReader(open(sys.argv[1])))
g = [float(r["gamma"]) for r in rows]
s = [float(r["shear_stress"]) for r in rows]
flip, other = [], []
for k in range(1, len(rows)):  # steps that cross a half-integer strain (a flip of the reduced tilt)
    (flip if int(g[k] + 0.5) != int(g[k - 1] + 0.5) else other).append(abs(s[k] - s[k - 1]))
other.sort()
print(f"|dsigma| per step: at the {len(flip)} flips median {st.median(flip):.3g} max {max(flip):.3g}; "
      f"elsewhere median {st.median(other):.3g}, 99th percentile {other[int(0.99 * len(other))]:.3g}")
for a, b in [(0, 1), (1, 10), (10, 50), (50, 100)]:
    sel = [i for i in range(len(rows)) if a < g[i] <= b]
    print(f"gamma in ({a}, {b}]: mean sigma_xz {st.mean(s[i] for i in sel):.3e}, worst max|f| "
          f"{max(float(rows[i]['max_force']) for i in sel):.2e}, evaluations per step "
          f"{st.mean(int(rows[i]['force_evals']) for i in sel):.0f}, not converged "
          f"{sum(rows[i]['status'] != 'converged' for i in sel)}")
EOF
       ;;
    5) [ -f "$OUT/relaxed.data" ] || "$BIN/jampack-shear" --sizes bd --N 2000 --phi 0.66 --seed 1 --minimizer fire --gamma-max 0 \
         --ftol 1e-14 --quiet --output "$OUT/relaxed.data" > "$OUT/relaxed.txt"
       for h in 1e-7 1e-8; do
         "$BIN/linear-response" --input "$OUT/relaxed.data" --minimizer fire --precision double --ftol 1e-14 --dgamma $h \
           > "$OUT/g_double_h$h.txt" 2>&1
         echo "h = $h: $(grep -E '^(g_linear_response|g_aqs_slope|relative_difference|status)' "$OUT/g_double_h$h.txt" | tr '\n' ' ')"
       done ;;
  esac
done
