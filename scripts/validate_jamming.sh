#!/usr/bin/env bash
# Validation of phi_J against the paper (docs/validation.md): jampack-jam from random starts for
# 3D BD and PD at several N, 8 samples each, with the SI's protocol (dphi 5e-4 halving below
# 1e-6, final cycle). Summaries land in out/validation/jam_<sizes>_<N>.txt, the packings at phi_J
# in out/validation/packings/jam_<sizes>_<N>_<k>.data (the EOS and constant-pressure runs of
# docs/validation.md start from them). One worker thread by default, as the table was run
# (results are bit-identical at any thread count; wall times are not).
#   scripts/validate_jamming.sh [N ...]      (default: 250 500 1000 2000)
#   SIZES="bd pd" SAMPLES=8 MINIMIZER=fire THREADS=1 from the environment
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out/validation/packings
threads=${THREADS:-1}
sizes_list=${SIZES:-"bd pd"}
samples=${SAMPLES:-8}
minimizer=${MINIMIZER:-fire}
for n in ${@:-250 500 1000 2000}; do
  for sizes in $sizes_list; do
    out=out/validation/jam_${sizes}_${n}.txt
    [ -s "$out" ] && grep -q '^status:' "$out" && { echo "have $out"; continue; }
    echo "jampack-jam --sizes $sizes --N $n --samples $samples --minimizer $minimizer"
    build/bin/jampack-jam --dim 3 --sizes "$sizes" --N "$n" --samples "$samples" --seed 1 \
      --minimizer "$minimizer" --threads "$threads" --output "out/validation/packings/jam_${sizes}_${n}.data" \
      > "$out.partial" 2> "out/validation/jam_${sizes}_${n}.log" || true
    mv "$out.partial" "$out"
    grep -E '^(phi_J_mean|phi_J_sem|wall_s|status):' "$out"
  done
done
