#!/usr/bin/env bash
# Constant-volume AQS of jammed packings on both sides of their own phi_j (paper Fig. 4, SI Figs.
# S1, S6, S8, S10, S11): every packing FILE (one sample each, jammed at its phi_j) is rescaled
# affinely to each packing fraction PHI (jampack-shear --rescale-phi; diameters kept), relaxed
# and sheared at constant volume to GAMMA_MAX in steps of DGAMMA (max |f| < 1e-14 every step).
# Below phi_j the relaxed start is unjammed and shear-jams at gamma_j (first sigma_xz above
# THRESHOLD: the SI's 1e-8 for PD, 1e-11 for BD); above it the start is isotropically jammed.
# Files cv_<stem>_phi<PHI>_s<k>.{txt,csv,log,data} (.data: the final packing, to go on from), where a file named <stem>_s<k>.data keeps its
# seed k (jam_scan.sh's names) and any other is the k-th FILE; a finished .txt is skipped, a run stopped by
# a signal runs again (scripts/lib/summary.sh), so the scan resumes and splits across sessions.
# ENSEMBLE=pressure (paper Figs. 2c-d and 3c-d, the SI's amount of dilation): the values are pressures P, and
# every packing is sheared at constant pressure P (enthalpy minimization from the file's own
# density: it is first compressed to P, then dilates under shear); files cp_<stem>_P<P>_s<k>.*
#   JOBS=2 DGAMMA=1e-3 GAMMA_MAX=0.5 scripts/reproduce/rescale_scan.sh OUTDIR "0.670 0.695" prep/*.data
#   ENSEMBLE=pressure scripts/reproduce/rescale_scan.sh OUTDIR "1e-4 1e-3" prep/*.data
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/summary.sh
bin=${BIN:-build/bin}
require_programs "$bin" jampack-shear
[ $# -ge 3 ] || { echo "usage: rescale_scan.sh OUTDIR \"PHI ...\" FILE..." >&2; exit 2; }
out=$1
values=$2
shift 2
jobs=${JOBS:-2}; dgamma=${DGAMMA:-1e-4}; gamma_max=${GAMMA_MAX:-0.5}; threshold=${THRESHOLD:-1e-8}
ensemble=${ENSEMBLE:-volume}
case $ensemble in
  volume) tag=cv; control=phi ;;
  pressure) tag=cp; control=P ;;
  *) echo "rescale_scan.sh: ENSEMBLE is '$ensemble'; it must be volume or pressure" >&2; exit 2 ;;
esac
for f in "$@"; do [ -f "$f" ] || { echo "rescale_scan.sh: no packing file '$f'" >&2; exit 2; }; done
mkdir -p "$out"
one() {  # value file ordinal
  local base f start
  base=$(basename "${2%.*}")
  if [[ $base =~ ^(.*)_s([0-9]+)$ ]]; then f="$out/${tag}_${BASH_REMATCH[1]}_$control$1_s${BASH_REMATCH[2]}"; else f="$out/${tag}_${base}_$control$1_s$3"; fi
  if [ "$ensemble" = pressure ]; then start=(--ensemble pressure --pressure "$1"); else start=(--rescale-phi "$1"); fi
  summary_done "$f.txt" && return 0
  summary_run "$f.txt" "$bin/jampack-shear" --input "$2" "${start[@]}" --stress-threshold "$threshold" --dgamma "$dgamma" \
    --gamma-max "$gamma_max" --quiet --csv "$f.csv" --output "$f.data" 2> "$f.log" ||
    { summary_not_run $? "$control $1 $base"; return 0; }
  echo "$control $1 $base: $(grep -E '^(gamma_j|phi|window_pressure|window_sigma_xz|wall_s|status):' "$f.txt" | tr '\n' ' ')"
}
export -f one summary_interrupted summary_done summary_run summary_not_run; export out bin dgamma gamma_max threshold ensemble tag control
for v in $values; do k=0; for f in "$@"; do k=$((k + 1)); echo "$v $f $k"; done; done | xargs -P "$jobs" -n 3 bash -c 'one "$@"' _
