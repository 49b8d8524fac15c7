#!/usr/bin/env bash
# Error of phi_J against run time (docs/accuracy.md): the jamming search on the same 3D BD
# samples (N = 250, seeds 1-4, FIRE) as dphi_min goes from 1e-3 to 1e-7 and as the force
# tolerance varies; reference: dphi_min = 1e-8 at max |f| < 1e-14. Without the final cycle
# unless the row says so, so that the bisection alone sets the bracket.
#   scripts/accuracy_jamming.sh            -> out/accuracy/jam_<label>.txt
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-build/bin}
mkdir -p out/accuracy
run() {  # label, extra options
  local label=$1; shift
  local out=out/accuracy/jam_${label}.txt
  [ -s "$out" ] && return
  "$bin/jampack-jam" --dim 3 --sizes bd --N 250 --samples 4 --seed 1 --minimizer fire --threads 1 "$@" \
    > "$out.partial" 2> /dev/null || true
  mv "$out.partial" "$out"
  echo "$label: $(grep -E '^(phi_J_mean|wall_s):' "$out" | tr '\n' ' ')"
}
run ref --dphi-min 1e-8 --final-cycle false
for d in 1e-3 1e-4 1e-5 1e-6 1e-7; do run "dphi${d}" --dphi-min "$d" --final-cycle false; done
for f in 1e-8 1e-10 1e-12; do run "ftol${f}" --dphi-min 1e-6 --final-cycle false --ftol "$f"; done
run final_cycle --dphi-min 1e-6 --final-cycle true
