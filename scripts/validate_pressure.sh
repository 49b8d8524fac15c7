#!/usr/bin/env bash
# Constant-pressure AQS validation (docs/validation.md; paper Fig. 2, 4 and SI Fig. S4): each
# packing named on the command line is sheared at each pressure by enthalpy minimization (FIRE,
# max |f| < 1e-14 and |P - P*| / P* < 1e-4 every step), dgamma = 1e-3 to gamma = 0.5; the
# steady state is the mean over gamma in [0.3, 0.5]. Rows land in out/validation/cp_<label>_<P>.txt
# (+ .csv); scripts/analyze_pressure.py fits mu_s(P) and P_s(phi_s).
#   scripts/validate_pressure.sh label=packing.data ...      (PRESSURES from the environment)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-build/bin}
pressures=${PRESSURES:-"1e-2 1e-3 1e-4"}
mkdir -p out/validation
for item in "$@"; do
  label=${item%%=*}
  file=${item#*=}
  for p in $pressures; do
    out=out/validation/cp_${label}_${p}
    [ -s "$out.txt" ] && continue
    "$bin/jampack-shear" --input "$file" --ensemble pressure --pressure "$p" --minimizer fire \
      --dgamma 1e-3 --gamma-max 0.5 --steady-from 0.3 --csv "$out.csv" > "$out.txt.partial" 2> /dev/null || true
    mv "$out.txt.partial" "$out.txt"
    echo "$label P=$p: $(grep -E '^(phi_initial|phi_s|mu_s|dilation|wall_s|status):' "$out.txt" | tr '\n' ' ')"
  done
done
