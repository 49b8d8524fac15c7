#!/usr/bin/env bash
# AQS over samples and control values (paper Fig. 2, 3a, Table S1, SI Fig. S4, S6, S8):
#   ENSEMBLE=pressure (default): for every pressure P and sample k, jampack-shear shears a random
#     3D BD packing (seed SEED + k, quenched from phi = 0.62) by enthalpy minimization (FIRE,
#     max |f| < 1e-14 and |P - P*| / P* < 1e-4 every step); files cp_N<N>_P<P>_s<seed>.*
#   ENSEMBLE=volume: for every packing fraction phi, a random packing quenched at phi, sheared at
#     constant volume (max |f| < 1e-14 every step); files cv_N<N>_phi<phi>_s<seed>.*
# at strain step DGAMMA to GAMMA_MAX. One summary (.txt), one series (.csv) and the final
# packing (.data, to continue the strain from) per run, written when the run ends; a run whose
# finished .txt exists is skipped, so a scan resumes where it stopped and sample ranges split
# across sessions (SEED, SAMPLES); a run stopped by a signal leaves no .txt and runs again
# (scripts/lib/summary.sh).
#   N=500 SAMPLES=8 JOBS=2 scripts/reproduce/shear_scan.sh OUTDIR "1e-5 1e-4 1e-3"
#   ENSEMBLE=volume scripts/reproduce/shear_scan.sh OUTDIR "0.650 0.660"
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/summary.sh
bin=${BIN:-build/bin}
require_programs "$bin" jampack-shear
out=$1
values=$2
n=${N:-500}; samples=${SAMPLES:-8}; seed=${SEED:-1}; jobs=${JOBS:-2}
dgamma=${DGAMMA:-1e-4}; gamma_max=${GAMMA_MAX:-0.6}; ensemble=${ENSEMBLE:-pressure}
case $ensemble in
  pressure | volume) ;;
  *) echo "shear_scan.sh: ENSEMBLE is '$ensemble'; it must be pressure or volume" >&2; exit 2 ;;
esac
mkdir -p "$out"
one() {  # value seed
  local f start
  if [ "$ensemble" = pressure ]; then
    f="$out/cp_N${n}_P$1_s$2"; start=(--phi 0.62 --ensemble pressure --pressure "$1")
  else
    f="$out/cv_N${n}_phi$1_s$2"; start=(--phi "$1")
  fi
  summary_done "$f.txt" && return 0
  summary_run "$f.txt" "$bin/jampack-shear" --dim 3 --sizes bd --N "$n" --seed "$2" "${start[@]}" --dgamma "$dgamma" \
    --gamma-max "$gamma_max" --quiet --csv "$f.csv" --output "$f.data" 2> "$f.log" ||
    { summary_not_run $? "$ensemble $1 seed=$2"; return 0; }
  echo "$ensemble $1 seed=$2: $(grep -E '^(phi|pressure|mu|wall_s|status):' "$f.txt" | tr '\n' ' ')"
}
export -f one summary_interrupted summary_done summary_run summary_not_run; export out n bin dgamma gamma_max ensemble
for v in $values; do for ((k = seed; k < seed + samples; ++k)); do echo "$v $k"; done; done |
  xargs -P "$jobs" -n 2 bash -c 'one "$@"' _
