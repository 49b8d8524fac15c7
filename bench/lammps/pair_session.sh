#!/usr/bin/env bash
# jampack's force evaluation and LAMMPS' pair loop on the same relaxed 3D BD packings, like for
# like and in one session (docs/performance.md, "LAMMPS on the same packing").
#
#   bench/lammps/pair_session.sh [build-dir] [N...]        (default N: 2000 1000000)
#
# For each N, back to back: bench_forces `relaxed/verlet/double/N/100` (energy, forces and
# virial every evaluation; fastest of 5 repetitions), then bench/lammps/run.sh on the same
# packing twice, force-only (LAMMPS' default: energy and virial only on thermo steps) and with
# ENERGY_EVERY_STEP=1 (energy and virial every step, as jampack computes them). Prints a header
# with the date, CPU, commit and load, then each figure in ns per particle per evaluation, and
# the ratios LAMMPS / jampack. Needs the `benchmarks` target of the build and LAMMPS' `lmp`.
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

echo "date $(date -u +%FT%TZ)"
echo "cpu $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores, $(grep -m1 -o -w avx512f /proc/cpuinfo || echo 'no avx512f'))"
echo "commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$here" diff --quiet 2>/dev/null || echo ' + working tree')"
echo "build $build: $(sed -n 's/^JAMPACK_NATIVE:BOOL=//p' "$build/CMakeCache.txt" | sed 's/^/JAMPACK_NATIVE=/') $(sed -n 's/^CMAKE_CXX_FLAGS:STRING=/CXXFLAGS=/p' "$build/CMakeCache.txt")"
echo "load $(cut -d' ' -f1-3 /proc/loadavg)"
for n in $sizes; do
  steps=2000
  [ "$n" -ge 100000 ] && steps=20
  jp=$("$build/bin/bench_forces" --benchmark_filter="^relaxed/verlet/double/$n/100\$" --benchmark_repetitions=5 \
         --benchmark_report_aggregates_only=true --benchmark_format=json 2> /dev/null |
       python3 -c 'import json,sys; b=[x for x in json.load(sys.stdin)["benchmarks"] if x.get("aggregate_name")=="min"][0]; print("%.2f %s" % (b["ns_per_particle"], b["label"]))')
  force_only=$("$here/run.sh" "$build" relaxed "$n" "$steps" | sed -n 's/^lammps_pair_ns_per_particle //p')
  every_step=$(ENERGY_EVERY_STEP=1 "$here/run.sh" "$build" relaxed "$n" "$steps" | sed -n 's/^lammps_pair_ns_per_particle //p')
  python3 - "$n" "$jp" "$force_only" "$every_step" "$steps" <<'PY'
import sys
n, jp, fo, ev, steps = sys.argv[1], sys.argv[2].split(), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
j = float(jp[0])
print(f"N {n}: jampack {j:.2f} ns/particle ({jp[1]}, energy+virial every evaluation, fastest of 5); "
      f"LAMMPS Pair {ev:.2f} with energy every step, {fo:.2f} force-only ({steps} evaluations, one run each); "
      f"LAMMPS/jampack like for like {ev / j:.2f}, against force-only {fo / j:.2f}")
PY
done
echo "end $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
