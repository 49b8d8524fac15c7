#!/usr/bin/env bash
# P_0' of the isotropic equation of state as a sample average (Table S1, Fig. 3a;
# docs/reproduction.md): per sample, the SI jamming search from a random BD start (PREPARE=thermal:
# from the thermal hard-sphere start of Methods (i), jampack-jam --prepare thermal), then
# isotropic compression from phi_J to EOS_TO in steps of 1e-4 (FIRE, max |f| < 1e-14 each),
# one CSV and one summary per sample, so that a run can be split over sessions by seed range.
# Then scripts/analyze_eos.py fits P = P_0' (phi / phi_J - 1) over 0 < phi/phi_J - 1 <= 0.05.
#
#   scripts/eos_samples.sh [build dir] [output dir]      env: N=500 SEEDS="1 2 ... 8" EOS_TO=0.70 PREPARE=random
set -euo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/eos}
N=${N:-500}
SEEDS=${SEEDS:-1 2 3 4 5 6 7 8}
EOS_TO=${EOS_TO:-0.70}
PREPARE=${PREPARE:-random}
case $PREPARE in
  random) prefix=bd; start=() ;;
  thermal) prefix=thermal_bd; start=(--prepare thermal) ;;
  *) echo "eos_samples.sh: PREPARE is '$PREPARE'; it must be random or thermal" >&2; exit 2 ;;
esac
mkdir -p "$OUT"
for s in $SEEDS; do
  tag="${prefix}_N${N}_s$s"
  [ -f "$OUT/$tag.txt" ] && grep -q '^status: converged' "$OUT/$tag.txt" && continue  # done in an earlier run
  "$BIN/jampack-jam" --N "$N" --seed "$s" "${start[@]}" --minimizer fire --eos-to "$EOS_TO" --threads 1 --quiet \
    --csv "$OUT/$tag.csv" > "$OUT/$tag.tmp" 2>&1 || true
  mv "$OUT/$tag.tmp" "$OUT/$tag.txt"
  echo "$tag: $(grep -E '^(phi_J_mean|status|wall_s):' "$OUT/$tag.txt" | tr '\n' ' ')"
done
