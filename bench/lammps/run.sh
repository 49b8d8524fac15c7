#!/usr/bin/env bash
# LAMMPS' pair loop on the benchmark packing, for docs/performance.md.
#
#   bench/lammps/run.sh [build-dir] [relaxed|random] [N] [steps]
#
# Writes the packing with jampack (build/bin/bench-write-packing, built by the `benchmarks`
# target), tabulates the harmonic pair V(r) = (1/2)(1 - r/D)^2, r < D, for the three BD pairs
# (LAMMPS has no harmonic/cut style; `pair_style table spline` interpolates the tabulated
# quadratic to ~1e-14), and runs `steps` force evaluations on the frozen packing (no time
# integration, so the atoms do not move; a Verlet list with the same 0.1 skin is built once).
# Prints LAMMPS' and jampack's energies and pressures, and the Pair time per evaluation per
# particle from LAMMPS' timing breakdown. Skips (exit 0) with the apt-get command where lmp is not
# installed (REQUIRE_LAMMPS=1: exit 1).
#
# Like for like: LAMMPS tallies energy and virial only on thermo steps, so with `thermo $steps`
# its Pair time is force-only, while jampack's evaluate always computes energy and virial.
# ENERGY_EVERY_STEP=1 adds a per-step energy tally (fix ave/time on pe and press every step), the
# setting that compares with jampack's figures.
set -euo pipefail
. "$(dirname "$0")/common.sh"

build=${1:-build}
kind=${2:-relaxed}
n=${3:-2000}
steps=${4:-1000}
lmp=${LMP:-lmp}
require_lammps bench/lammps/run.sh
writer="$build/bin/bench-write-packing"
if [ ! -x "$writer" ]; then
  echo "bench/lammps/run.sh: $writer missing; run: cmake --build $build --target benchmarks" >&2
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$writer" "$kind" "$n" "$work/packing.data" | tee "$work/jampack.txt"

# the tabulated pair (common.sh)
write_harmonic_table "$work/harmonic.table"

cat > "$work/in.pair" <<IN
$(lammps_head "$work/packing.data" "$work/harmonic.table")
thermo_style custom step pe press
thermo_modify format float %.17g
$( [ "${ENERGY_EVERY_STEP:-0}" = 1 ] && printf 'variable e equal pe\nvariable p equal press\nfix tally all ave/time 1 1 1 v_e v_p\n' )
thermo $steps
run $steps
IN

(cd "$work" && "$lmp" -in in.pair -log log.lammps -screen none) || { cat "$work/log.lammps" >&2; exit 1; }
python3 - "$work/log.lammps" "$n" "$steps" "$work/jampack.txt" <<'PY'
import re, sys
log, n, steps, jp = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
text = open(log).read()
vals = dict(l.split() for l in open(jp) if l.strip())
rows = re.findall(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s*$", text, re.M)
pe, press = float(rows[-1][1]), float(rows[-1][2])
pair = re.search(r"^Pair\s*\|\s*(\S+)", text, re.M)
neigh = re.search(r"^Neigh\s*\|\s*(\S+)", text, re.M)
loop = re.search(r"Loop time of (\S+) on (\d+) procs", text)
ver = re.search(r"LAMMPS \((.*?)\)", text)
print(f"lammps_version {ver.group(1) if ver else 'unknown'}")
print(f"lammps_energy_per_particle {pe:.17g}")
print(f"energy_relative_difference {abs(pe - float(vals['jampack_energy_per_particle'])) / float(vals['jampack_energy_per_particle']):.3g}")
print(f"lammps_pressure {press:.17g}")
print(f"pressure_relative_difference {abs(press - float(vals['jampack_pressure'])) / float(vals['jampack_pressure']):.3g}")
print(f"lammps_procs {loop.group(2)}")
print(f"lammps_pair_seconds {pair.group(1)}")
print(f"lammps_neigh_seconds {neigh.group(1)}")
print(f"lammps_pair_ns_per_particle {float(pair.group(1)) * 1e9 / (steps * n):.2f}")
PY
