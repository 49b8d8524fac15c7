#!/usr/bin/env bash
# The SI's jamming search against cheaper final cycles, on the same starts (issue 11 item 2;
# docs/performance.md "A cheaper final cycle"): for each seed, build/bin/trace-jamming (3D BD,
# N, random start quenched at 0.6, FIRE to max |f| < 1e-14) runs
#   ref   the SI's search (final compression 1e-5, decompression 1e-6);
#   skin  the same search with a Verlet skin of 0.12 instead of 0.1: the same forces summed in
#         another order, i.e. the reference's own sensitivity to rounding;
#   f5    decompression steps of half the distance to the phi_J extrapolated from E ~ dphi^2;
#   f25   the same with a quarter of the distance;
#   f5c4  that, and final compression steps of 1e-4.
# One summary (.txt) and one CSV (a row per minimization) per run; a run whose summary exists
# is skipped, so seed ranges split across sessions. Then scripts/analyze_jamming_routes.py DIR.
#
#   scripts/jamming_routes.sh OUTDIR FIRST_SEED LAST_SEED        env: N=500 BIN=build/bin
set -euo pipefail
out=${1:?usage: scripts/jamming_routes.sh OUTDIR FIRST_SEED LAST_SEED}
first=${2:?first seed}
last=${3:?last seed}
bin=${BIN:-build/bin}
n=${N:-500}
mkdir -p "$out"
run() {  # name seed options...
  local f="$out/$1_N${n}_s$2" k=$2
  shift 2
  [ -s "$f.txt" ] && return 0
  "$bin/trace-jamming" --N "$n" --seed "$k" --csv "$f.csv" "$@" > "$f.txt.partial" || true
  mv "$f.txt.partial" "$f.txt"
}
for ((seed = first; seed <= last; ++seed)); do
  run ref "$seed"
  run skin "$seed" --skin 0.12
  run f5 "$seed" --final-decompress-fraction 0.5
  run f25 "$seed" --final-decompress-fraction 0.25
  run f5c4 "$seed" --final-decompress-fraction 0.5 --final-compress-step 1e-4
done
