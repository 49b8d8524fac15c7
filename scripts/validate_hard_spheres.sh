#!/usr/bin/env bash
# Validation table of docs/hard_spheres.md: beta P / rho from EDMD (collision virial, Andersen
# thermostat) and from MC (contact value; swap MC for bd/pd, local MC for mono) against BMCSL,
# for mono, BD and PD at phi = 0.30, 0.40, 0.50 in 3D.
#
#   scripts/validate_hard_spheres.sh [build/bin] [N] [EDMD time] [MC sweeps]   > table.md
set -euo pipefail
bin=${1:-build/bin}
n=${2:-2000}
time=${3:-40}
sweeps=${4:-2000}
get() { awk -v k="$1" -F': ' '$1 == k { print $2 }'; }
echo "| sizes | phi | BMCSL | EDMD | (EDMD-BMCSL)/BMCSL | MC | (MC-BMCSL)/BMCSL | EDMD vs MC (sigma) | mean free time | MC swap acc. |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for sizes in mono bd pd; do
  for phi in 0.30 0.40 0.50; do
    method=swap; [ "$sizes" = mono ] && method=mc
    md=$("$bin/jampack-hs" --sizes "$sizes" --N "$n" --phi "$phi" --seed 1 --method edmd --time "$time")
    mc=$("$bin/jampack-hs" --sizes "$sizes" --N "$n" --phi "$phi" --seed 1 --method "$method" --sweeps "$sweeps")
    python3 - "$sizes" "$phi" <<PY
import sys
def parse(t):
    return {l.split(': ',1)[0]: l.split(': ',1)[1] for l in t.strip().splitlines() if ': ' in l}
md = parse("""$md"""); mc = parse("""$mc""")
b = float(md['bmcsl']); zm, em = float(md['beta_p_over_rho']), float(md['beta_p_over_rho_error'])
zc, ec = float(mc['beta_p_over_rho']), float(mc['beta_p_over_rho_error'])
acc = mc['swap_acceptance']
acc = '-' if acc == 'nan' else '%.3f' % float(acc)
print('| %s | %s | %.4f | %.4f +- %.4f | %+.2f%% | %.4f +- %.4f | %+.2f%% | %.1f | %.4f | %s |' % (
    sys.argv[1], sys.argv[2], b, zm, em, 100*(zm-b)/b, zc, ec, 100*(zc-b)/b, abs(zm-zc)/(em*em+ec*ec)**0.5,
    float(md['mean_free_time']), acc))
PY
  done
done
