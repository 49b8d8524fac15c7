#!/usr/bin/env bash
# phi_j after mechanical annealing against the annealing density (docs/validation.md; paper SI:
# phi_j rises with the annealing density and the amplitude, within about [0.648, 0.661]).
# 3D BD from random starts: the SI search for phi_J, compression to phi_a, cyclic AQS with
# gamma_max = 0.07, dgamma = 1e-3 until the absorbing state (at most 50 cycles), then the search
# for phi_j of the annealed packing. Writes out/validation/anneal_<N>_<phi_a>.txt and the
# packings at phi_j (packings/anneal_<N>_<phi_a>_<k>.data).
#   scripts/validate_annealing.sh [phi_a ...]     (N, SAMPLES from the environment)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-build/bin}
n=${N:-250}
samples=${SAMPLES:-2}
mkdir -p out/validation/packings
for pa in ${@:-0.648 0.652 0.656 0.660}; do
  out=out/validation/anneal_${n}_${pa}.txt
  [ -s "$out" ] && continue
  "$bin/jampack-jam" --dim 3 --sizes bd --N "$n" --samples "$samples" --seed 1 --minimizer fire \
    --threads 1 --anneal-phi "$pa" --anneal-amplitude 0.07 --anneal-dgamma 1e-3 --anneal-cycles 50 \
    --output "out/validation/packings/anneal_${n}_${pa}.data" > "$out.partial" 2> "${out%.txt}.log" || true
  mv "$out.partial" "$out"
  echo "phi_a $pa: $(grep -E '^(phi_J_mean|phi_j_annealed_mean|phi_j_annealed_sem|wall_s|status):' "$out" | tr '\n' ' ')"
done
