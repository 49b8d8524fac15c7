#!/usr/bin/env bash
# Constant-pressure AQS over samples and pressures (paper Fig. 2, 3a, Table S1, SI Fig. S4):
# for every pressure P and sample k, jampack-shear shears a random 3D BD packing (seed SEED + k,
# quenched from phi = 0.62) by enthalpy minimization (FIRE, max |f| < 1e-14 and
# |P - P*| / P* < 1e-4 every step) at strain step DGAMMA to GAMMA_MAX. One summary (.txt) and
# one series (.csv) per run and its final packing (.data, to continue the strain from), written
# when the run ends; a run whose .txt exists is skipped, so
# the scan resumes where it stopped and sample ranges split across sessions (SEED, SAMPLES).
#   N=500 SAMPLES=8 JOBS=2 scripts/reproduce/cp_scan.sh OUTDIR "1e-5 1e-4 1e-3"
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${BIN:-build/bin}
out=$1
pressures=$2
n=${N:-500}; samples=${SAMPLES:-8}; seed=${SEED:-1}; jobs=${JOBS:-2}
dgamma=${DGAMMA:-1e-4}; gamma_max=${GAMMA_MAX:-0.6}
mkdir -p "$out"
one() {  # P k
  local f="$out/cp_N${n}_P$1_s$(($2))"
  [ -s "$f.txt" ] && return 0
  "$bin/jampack-shear" --dim 3 --sizes bd --N "$n" --phi 0.62 --seed "$2" --ensemble pressure --pressure "$1" \
    --dgamma "$dgamma" --gamma-max "$gamma_max" --quiet --csv "$f.csv" --output "$f.data" > "$f.txt.partial" 2> "$f.log" || true
  mv "$f.txt.partial" "$f.txt"
  echo "P=$1 seed=$2: $(grep -E '^(phi|pressure|mu|wall_s|status):' "$f.txt" | tr '\n' ' ')"
}
export -f one; export out n bin dgamma gamma_max
for p in $pressures; do for ((k = seed; k < seed + samples; ++k)); do echo "$p $k"; done; done |
  xargs -P "$jobs" -n 2 bash -c 'one "$@"' _
