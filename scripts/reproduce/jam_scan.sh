#!/usr/bin/env bash
# Jamming densities from thermal hard-sphere starts over samples and control values (paper
# Methods (i) and (ii); issue 10):
#   PREPARE=thermal (default): for every LS growth rate g and sample k, jampack-jam makes 3D
#     hard spheres (--sizes SIZES, default bd) at phi = 0.363 (MC), compresses them by LS at rate g
#     until beta P / rho = 1000, and runs the SI's T = 0 search; files thermal_<sizes>_N<N>_g<g>_s<seed>.*
#   PREPARE=swap: for every phi_g, PD (default) hard spheres compressed by LS (g = 1e-3) to 0.55,
#     then up the ladder of rungs LADDER_STEP (0.01) apart, RUNG_CYCLES (1000) hybrid cycles at each
#     (MD_TIME 0.1 of EDMD and CYCLE_SWEEPS 50 swap sweeps per cycle), HYBRID_CYCLES (400) at phi_g,
#     then the search (jampack-jam's defaults; LADDER_STEP=0 MD_TIME=1 CYCLE_SWEEPS=1 is the plain
#     route of docs/data/issue10/pd_swap_phig); files swap_<sizes>_N<N>_phig<phi_g>_s<seed>.*
#   PREPARE=random: the values are ignored (one run per sample, the SI's random start)
# JAM_OPTS: more jampack-jam options for every run (e.g. the cheaper final cycle of
#   docs/performance.md, "--final-decompress-fraction 0.5 --final-compress-step 1e-4")
# FIRE, max |f| < 1e-14 at every density (the programs' defaults). One summary (.txt) and the
# packing at phi_J (.data) per run, written when the run ends; a run whose .txt exists is
# skipped, so a scan resumes where it stopped and sample ranges split across sessions (SEED, SAMPLES);
# a run stopped by a signal leaves no .txt and runs again (scripts/lib/summary.sh).
#   N=500 SAMPLES=2 JOBS=1 scripts/reproduce/jam_scan.sh OUTDIR "1 1e-1 1e-2 1e-3"
#   PREPARE=swap N=1000 SAMPLES=4 scripts/reproduce/jam_scan.sh OUTDIR "0.55 0.60 0.62 0.63 0.64"
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/summary.sh
bin=${BIN:-build/bin}
require_programs "$bin" jampack-jam
out=$1
values=${2:-0}
n=${N:-500}; samples=${SAMPLES:-8}; seed=${SEED:-1}; jobs=${JOBS:-2}
prepare=${PREPARE:-thermal}; cycles=${HYBRID_CYCLES:-400}
ladder=(--ladder-step "${LADDER_STEP:-0.01}" --rung-cycles "${RUNG_CYCLES:-1000}" --md-time "${MD_TIME:-0.1}" --cycle-sweeps "${CYCLE_SWEEPS:-50}")
case $prepare in
  thermal) sizes=${SIZES:-bd} ;;
  swap) sizes=${SIZES:-pd} ;;
  random) sizes=${SIZES:-bd}; values=0 ;;
  *) echo "jam_scan.sh: PREPARE is '$prepare'; it must be thermal, swap or random" >&2; exit 2 ;;
esac
mkdir -p "$out"
one() {  # value seed
  local f opts
  case $prepare in
    thermal) f="$out/thermal_${sizes}_N${n}_g$1_s$2"; opts=(--prepare thermal --growth-rate "$1") ;;
    swap) f="$out/swap_${sizes}_N${n}_phig$1_s$2"; opts=(--prepare swap --phi-g "$1" --hybrid-cycles "$cycles" $ladder_opts) ;;
    random) f="$out/random_${sizes}_N${n}_s$2"; opts=() ;;
  esac
  summary_done "$f.txt" && return 0
  # shellcheck disable=SC2086 # JAM_OPTS is a list of options
  summary_run "$f.txt" "$bin/jampack-jam" --dim 3 --sizes "$sizes" --N "$n" --seed "$2" --threads 1 --quiet "${opts[@]}" \
    $jam_opts --output "$f.data" 2> "$f.log" ||
    { summary_not_run $? "$prepare $1 seed=$2"; return 0; }
  echo "$prepare $1 seed=$2: $(grep -E '^(phi_J_mean|hs_phi_mean|hs_beta_p_over_rho_mean|wall_s|status):' "$f.txt" | tr '\n' ' ')"
}
ladder_opts="${ladder[*]}"
jam_opts=${JAM_OPTS:-}
export -f one summary_interrupted summary_done summary_run summary_not_run; export out n bin prepare sizes cycles ladder_opts jam_opts
for v in $values; do for ((k = seed; k < seed + samples; ++k)); do echo "$v $k"; done; done |
  xargs -P "$jobs" -n 2 bash -c 'one "$@"' _
