#!/usr/bin/env bash
# Error of phi_J against run time (docs/accuracy.md): the jamming search on the same 3D BD
# samples (N = 250, FIRE) as dphi_min goes from 1e-3 to 1e-7 (seeds 1-4) and as the force
# tolerance varies (seeds 1-16: a looser tolerance changes the path from the first
# minimization on, so its effect is a shift of the sample mean); reference: dphi_min = 1e-8 at
# max |f| < 1e-14. Without the final cycle unless the row says so, so that the bisection alone
# sets the bracket.
#   scripts/accuracy_jamming.sh            -> out/accuracy/jam_<label>.txt
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-build/bin}
mkdir -p out/accuracy
run() {  # label, samples, extra options
  local label=$1 samples=$2; shift 2
  local out=out/accuracy/jam_${label}.txt
  [ -s "$out" ] && return
  "$bin/jampack-jam" --dim 3 --sizes bd --N 250 --samples "$samples" --seed 1 --minimizer fire --threads 1 "$@" \
    > "$out.partial" 2> /dev/null || true
  mv "$out.partial" "$out"
  echo "$label: $(grep -E '^(phi_J_mean|wall_s):' "$out" | tr '\n' ' ')"
}
run ref 16 --dphi-min 1e-8 --final-cycle false
for d in 1e-3 1e-4 1e-5 1e-6 1e-7; do run "dphi${d}" 4 --dphi-min "$d" --final-cycle false; done
for f in 1e-8 1e-10 1e-12; do run "ftol${f}" 16 --dphi-min 1e-6 --final-cycle false --ftol "$f"; done
run final_cycle 4 --dphi-min 1e-6 --final-cycle true
