#!/usr/bin/env bash
# The README's main job on a small default case: shear jamming of a frictionless packing.
# 500 bidisperse harmonic spheres, mechanically annealed at phi = 0.652 by cyclic shear (so they
# are unjammed at a density above phi_J; examples/data/README.md), are sheared at constant
# volume by AQS (FIRE, max force < 1e-14 each step) until they jam near gamma = 0.1. Writes
# out/demo_shear.csv (one row a strain step), out/demo_final.data and the plot
# out/demo_shear.png (sigma_xz, P and Z_NR against gamma). About 10 s on one core (native build).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out
build/bin/jampack-shear --input examples/data/annealed_bd500_phi0.652.data --minimizer fire \
  --dgamma 1e-3 --gamma-max 0.13 --csv out/demo_shear.csv --output out/demo_final.data
/usr/bin/python3 examples/plot_shear.py out/demo_shear.csv out/demo_shear.png
