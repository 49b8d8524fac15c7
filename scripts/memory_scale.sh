#!/usr/bin/env bash
# Memory against N (issue 17 item 5): the peak resident set of the programs on random 3D BD
# packings at phi = 0.66, from N = 2000 to 1e6, in bytes per particle above a run at N = 8 (the
# program's own code, libraries and buffers). Two runs a size:
#   measure: jampack-measure, one evaluation with its neighbor list (scene, positions, list);
#   relax:   jampack-shear --gamma-max 0, 200 FIRE iterations (adds the minimizer's vectors).
# The input file is read in both; nothing quadratic in N may show as a growing bytes/particle.
#
#   scripts/memory_scale.sh [build dir] [output dir] [sizes]   (default build, out/memory, "2000 16000 128000 1000000")
set -euo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/memory}
SIZES=${3:-2000 16000 128000 1000000}
mkdir -p "$OUT"
peak_kb() {  # command...: its peak RSS in kB (GNU time's %M)
  /usr/bin/time -f '%M' -o "$OUT/time.txt" "$@" > /dev/null 2>&1 || true
  tail -1 "$OUT/time.txt"
}
runs() {  # N: "measure_kb relax_kb"
  local data=$OUT/bd_$1.data
  "$BIN/jampack-generate" --dim 3 --sizes bd --N "$1" --phi 0.66 --seed 1 --output "$data" > /dev/null
  local m r
  m=$(peak_kb "$BIN/jampack-measure" --input "$data")
  r=$(peak_kb "$BIN/jampack-shear" --input "$data" --gamma-max 0 --max-iterations 200 --quiet)
  rm -f "$data"
  echo "$m $r"
}
read -r base_m base_r <<< "$(runs 8)"
echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $(lscpu | awk -F: '/Model name/ { gsub(/^ +/, "", $2); print $2; exit }'), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
echo "# baseline at N = 8: measure $base_m kB, relax $base_r kB"
echo "N,measure_peak_kB,measure_bytes_per_particle,relax_peak_kB,relax_bytes_per_particle"
for n in $SIZES; do
  read -r m r <<< "$(runs "$n")"
  awk -v n="$n" -v m="$m" -v r="$r" -v bm="$base_m" -v br="$base_r" \
    'BEGIN { printf "%d,%d,%.0f,%d,%.0f\n", n, m, (m - bm) * 1024 / n, r, (r - br) * 1024 / n }'
done
