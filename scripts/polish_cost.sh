#!/usr/bin/env bash
# The polish route of docs/stability.md (b), side by side in one run: the double relaxation of
# the N = 2000, phi = 0.66 BD packing (FIRE, SIMD kernel, max |f| < 1e-14), then its polish to
# the floors of issue 14 (long double 1e-17, quad 1e-28) by Newton (minimize/newton.hpp: Hessian
# factorized in double, forces in the high scalar) and by FIRE in the high scalar, each timed.
# Prints one line per route and its cost over the double relaxation's wall time.
#
#   scripts/polish_cost.sh [build dir] [output dir] [repeats]     (default build, out/polish, 1)
set -euo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/polish}
REPEATS=${3:-1}
mkdir -p "$OUT"
value() { awk -v k="$1:" '$1 == k { print $2 }' "$2"; }
row() {  # route file base_s
  printf '%-34s %-8s %-11s %8s %12s %9.3f %7.2f\n' "$1" "$(value status "$2")" "$(value precision "$2")" \
    "$(value force_evals "$2")" "$(value max_force "$2")" "$(value wall_s "$2")" \
    "$(awk -v a="$(value wall_s "$2")" -v b="$3" 'BEGIN { print a / b }')"
}
for rep in $(seq 1 "$REPEATS"); do
  "$BIN/jampack-shear" --sizes bd --N 2000 --phi 0.66 --seed 1 --minimizer fire --gamma-max 0 --ftol 1e-14 \
    --quiet --output "$OUT/relaxed.data" > "$OUT/double_$rep.txt"
  base=$(value wall_s "$OUT/double_$rep.txt")
  for pt in long-double:1e-17 quad:1e-28; do
    p=${pt%%:*} t=${pt##*:}
    for m in newton fire; do
      "$BIN/trace-relaxation" --input "$OUT/relaxed.data" --dgamma 0 --minimizer $m --precision $p --ftol $t \
        --quiet --csv "$OUT/polish_${m}_${p}_$rep.csv" > "$OUT/polish_${m}_${p}_$rep.txt"
    done
  done
  echo "== repeat $rep ($(lscpu | awk -F: '/Model name/ { gsub(/^ +/, "", $2); print $2 }'), load $(cut -d' ' -f1 /proc/loadavg))"
  printf '%-34s %-8s %-11s %8s %12s %9s %7s\n' route status precision evals max_force wall_s x_double
  row "double relaxation (FIRE, SIMD)" "$OUT/double_$rep.txt" "$base"
  for p in long-double quad; do
    for m in newton fire; do row "polish by $m" "$OUT/polish_${m}_${p}_$rep.txt" "$base"; done
  done
done
