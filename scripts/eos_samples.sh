#!/usr/bin/env bash
# P_0' of the isotropic equation of state as a sample average (Table S1, Fig. 3a;
# docs/reproduction.md): per sample, the SI jamming search from a random BD start, then
# isotropic compression from phi_J to EOS_TO in steps of 1e-4 (FIRE, max |f| < 1e-14 each),
# one CSV and one summary per sample, so that a run can be split over sessions by seed range.
# Then scripts/analyze_eos.py fits P = P_0' (phi / phi_J - 1) over 0 < phi/phi_J - 1 <= 0.05.
#
#   scripts/eos_samples.sh [build dir] [output dir]      env: N=500 SEEDS="1 2 ... 8" EOS_TO=0.70
set -euo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/eos}
N=${N:-500}
SEEDS=${SEEDS:-1 2 3 4 5 6 7 8}
EOS_TO=${EOS_TO:-0.70}
mkdir -p "$OUT"
for s in $SEEDS; do
  tag="bd_N${N}_s$s"
  [ -f "$OUT/$tag.txt" ] && grep -q '^status: converged' "$OUT/$tag.txt" && continue  # done in an earlier run
  "$BIN/jampack-jam" --N "$N" --seed "$s" --minimizer fire --eos-to "$EOS_TO" --threads 1 --quiet \
    --csv "$OUT/$tag.csv" > "$OUT/$tag.tmp" 2>&1 || true
  mv "$OUT/$tag.tmp" "$OUT/$tag.txt"
  echo "$tag: $(grep -E '^(phi_J_mean|status|wall_s):' "$OUT/$tag.txt" | tr '\n' ' ')"
done
