#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang and runs each for SECONDS (default 60) on its
# seed corpus (fuzz/corpus/<target>, plus examples/data for the LAMMPS reader) and dictionary.
# Exits non-zero if any target finds a crash; the crashing input is left as
# BUILD/smoke/<target>-crash-*, to be turned into a doctest regression (docs/reliability.md).
#   scripts/fuzz_smoke.sh [SECONDS] [BUILD]      (BUILD defaults to build-fuzz)
# Environment: JAMPACK_FUZZ_CXX (default clang++-14), JOBS (build jobs, default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
build=${2:-build-fuzz}
cxx=${JAMPACK_FUZZ_CXX:-clang++-14}
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug -DJAMPACK_BUILD_FUZZERS=ON \
  -DJAMPACK_BUILD_TESTS=OFF -DJAMPACK_BUILD_EXAMPLES=OFF -DJAMPACK_BUILD_BENCHMARKS=OFF > "$build/configure.log"
cmake --build "$build" --target fuzzers -j"${JOBS:-2}" > "$build/build.log"
status=0
for t in lammps_data extended_xyz options; do
  work="$build/smoke/$t"
  rm -rf "$work"
  mkdir -p "$work"
  seeds=("fuzz/corpus/$t")
  if [ "$t" = lammps_data ]; then seeds+=(examples/data); fi
  set +e
  "$build/bin/fuzz_$t" -max_total_time="$secs" -max_len=8192 -dict="fuzz/$t.dict" -print_final_stats=1 \
    -artifact_prefix="$build/smoke/$t-" "$work" "${seeds[@]}" > "$build/smoke/$t.log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/smoke/$t.log")
  cov=$(grep -o 'cov: [0-9]*' "$build/smoke/$t.log" | tail -1)
  echo "fuzz_smoke: fuzz_$t: ${secs} s, ${runs:-?} executions, ${cov:-cov: ?}, exit ${rc}"
  if [ "$rc" -ne 0 ]; then
    status=1
    grep -E "ERROR|SUMMARY|jampack fuzz|Test unit written" "$build/smoke/$t.log" | head -20
  fi
done
exit $status
