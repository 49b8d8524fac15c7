#!/usr/bin/env bash
# jampack's force evaluation and LAMMPS' pair loop on the same relaxed 3D BD packings, like for
# like and in one session (docs/performance.md, "LAMMPS on the same packing").
#
#   bench/lammps/pair_session.sh [build-dir] [N...]        (default N: 2000 1000000)
#
# For each N, REPEATS (default 5) interleaved repetitions of: bench_forces
# `relaxed/verlet/double/N/100` (energy, forces and virial every evaluation), then
# bench/lammps/run.sh on the same packing with ENERGY_EVERY_STEP=1 (energy and virial every
# step, as jampack computes them) and force-only (LAMMPS' default: energy and virial only on
# thermo steps). The speed of a shared machine changes from minute to minute (the same kernel
# ran at 13.7 and 19.4 ns a minute apart), so the repetitions are interleaved and the fastest of
# each is compared. Prints a header with the date, CPU, commit and load, every figure in ns per
# particle per evaluation, and the ratios LAMMPS / jampack. Needs the `benchmarks` target of the
# build and LAMMPS' `lmp`.
set -euo pipefail
here=$(dirname "$0")
build=${1:-build}
shift || true
sizes=${*:-2000 1000000}
for prog in bench_forces bench-write-packing; do
  [ -x "$build/bin/$prog" ] || { echo "pair_session.sh: $build/bin/$prog missing (cmake --build $build --target benchmarks)" >&2; exit 1; }
done
REQUIRE_LAMMPS=1
. "$here/common.sh"
require_lammps bench/lammps/pair_session.sh

provenance "$build"
repeats=${REPEATS:-5}
for n in $sizes; do
  steps=2000
  [ "$n" -ge 100000 ] && steps=20
  jp=() fo=() ev=()
  for ((r = 0; r < repeats; r++)); do  # interleaved, so that a slow phase of the machine hits all three
    jp+=("$("$build/bin/bench_forces" --benchmark_filter="^relaxed/verlet/double/$n/100\$" --benchmark_format=json 2> /dev/null |
            python3 -c 'import json,sys; b=json.load(sys.stdin)["benchmarks"][0]; print("%.2f" % b["ns_per_particle"])')")
    ev+=("$(ENERGY_EVERY_STEP=1 "$here/run.sh" "$build" relaxed "$n" "$steps" | sed -n 's/^lammps_pair_ns_per_particle //p')")
    fo+=("$("$here/run.sh" "$build" relaxed "$n" "$steps" | sed -n 's/^lammps_pair_ns_per_particle //p')")
  done
  python3 - "$n" "$steps" "${jp[*]}" "${ev[*]}" "${fo[*]}" <<'PY'
import sys
n, steps = sys.argv[1], sys.argv[2]
jp, ev, fo = ([float(x) for x in a.split()] for a in sys.argv[3:6])
print(f"N {n}: {len(jp)} interleaved repetitions, ns per particle per evaluation")
print(f"  jampack (energy+virial every evaluation): {' '.join(f'{x:.2f}' for x in jp)}")
print(f"  LAMMPS Pair, energy every step ({steps} evaluations): {' '.join(f'{x:.2f}' for x in ev)}")
print(f"  LAMMPS Pair, force-only: {' '.join(f'{x:.2f}' for x in fo)}")
print(f"  fastest: jampack {min(jp):.2f}, LAMMPS {min(ev):.2f} like for like ({min(ev) / min(jp):.2f}x), "
      f"{min(fo):.2f} force-only ({min(fo) / min(jp):.2f}x); "
      f"repetition by repetition like for like {min(e / j for e, j in zip(ev, jp)):.2f}-{max(e / j for e, j in zip(ev, jp)):.2f}x")
PY
done
provenance_end
