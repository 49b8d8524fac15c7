#!/usr/bin/env bash
# The measurements of docs/stability.md on the N = 2000, phi = 0.66 BD packing of
# docs/accuracy.md (3D, harmonic, seed 1), in a build with JAMPACK_QUAD and Spectra:
#   1. the double minimum: FIRE from the random start to max |f| < 1e-14 (the SIMD kernel in a
#      native build), written to relaxed.data;
#   2. the floor of each scalar: from that minimum, FIRE with an unreachable tolerance (1e-40)
#      for 30,000 evaluations (6,000 in quad), the max force after every evaluation in floor_<p>.csv;
#   3. the polish route: from the double minimum to the floors (long double 1e-17,
#      quad 1e-28), against relaxing the random start in long double and quad from the start;
#   4. G from linear response against the AQS slope (steps of 1e-7 either side), per scalar.
# Each program prints key: value lines (force_evals, wall_s, max_force, status, ...).
#
#   scripts/stability.sh [build dir] [output dir]      (default build, out/stability)
set -euo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/stability}
mkdir -p "$OUT"
start=(--sizes bd --N 2000 --phi 0.66 --seed 1 --minimizer fire --gamma-max 0)

echo "== 1. double minimum"
"$BIN/jampack-shear" "${start[@]}" --ftol 1e-14 --output "$OUT/relaxed.data" | tee "$OUT/double.txt"

echo "== 2. floors from the double minimum"
for pm in double:30000 long-double:30000 quad:6000; do
  p=${pm%%:*} m=${pm##*:}
  "$BIN/trace-relaxation" --input "$OUT/relaxed.data" --dgamma 0 --minimizer fire --precision $p --ftol 1e-40 \
    --max-iterations $m --csv "$OUT/floor_$p.csv" | tee "$OUT/floor_$p.txt" || true
  awk -F, 'NR > 1 && (m == "" || $5 + 0 < m) { m = $5 + 0; e = $3 } END { print "floor: " m " at evaluation " e }' "$OUT/floor_$p.csv"
done

echo "== cost per force evaluation, side by side (300 evaluations after a strain step of 1e-4)"
for p in double long-double quad; do
  "$BIN/trace-relaxation" --input "$OUT/relaxed.data" --dgamma 1e-4 --minimizer fire --precision $p --ftol 1e-40 \
    --max-iterations 300 --csv "$OUT/timing_$p.csv" | tee "$OUT/timing_$p.txt" || true
done

echo "== 3. polish from the double minimum, and high precision from the start"
for pt in long-double:1e-17 quad:1e-28; do
  p=${pt%%:*} t=${pt##*:}
  "$BIN/trace-relaxation" --input "$OUT/relaxed.data" --dgamma 0 --minimizer fire --precision $p --ftol $t \
    --csv "$OUT/polish_$p.csv" | tee "$OUT/polish_$p.txt"
  "$BIN/jampack-shear" "${start[@]}" --precision $p --ftol $t | tee "$OUT/start_$p.txt"
done

echo "== 4. G: linear response against the AQS slope"
for pt in double:1e-14 long-double:1e-17 quad:1e-28; do
  p=${pt%%:*} t=${pt##*:}
  "$BIN/linear-response" --input "$OUT/relaxed.data" --minimizer fire --precision $p --ftol $t --dgamma 1e-7 \
    | tee "$OUT/g_$p.txt"
done
