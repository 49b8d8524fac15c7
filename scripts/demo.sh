#!/usr/bin/env bash
# The README's main job on a small default case: a 3D bidisperse packing of 500 harmonic spheres
# at phi = 0.645, relaxed (unjammed) and sheared at constant volume by AQS until it shear-jams;
# writes out/demo_shear.csv (one row a strain step), out/demo_final.data and the plot
# out/demo_shear.png (sigma_xz and Z_NR against gamma). About half a minute on one core.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out
build/bin/jampack-shear --sizes bd --N 500 --phi 0.645 --seed 3 --minimizer fire \
  --dgamma 1e-3 --gamma-max 0.04 --csv out/demo_shear.csv --output out/demo_final.data
/usr/bin/python3 examples/plot_shear.py out/demo_shear.csv out/demo_shear.png
