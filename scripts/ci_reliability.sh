#!/usr/bin/env bash
# The reliability part of CI (issue 15, docs/reliability.md), run by .ci/run after the main suite:
#  1. the doctest suite built with AddressSanitizer and UndefinedBehaviorSanitizer (GCC, -O1 -g1,
#     JAMPACK_SANITIZE=ON, build-asan/; the physics tests in double, the readers and writers in
#     every scalar) and with -march=native (JAMPACK_TEST_NATIVE=ON: every test on the SIMD kernel
#     path, while the main ctest ran the portable suite), every doctest executable run; the
#     compile-only, compile-fail and install tests are left out (no code of theirs runs; the main
#     ctest ran them), so are the programs (JAMPACK_BUILD_EXAMPLES=OFF: they are shell scripts around the
#     release tools);
#  2. the fuzz smoke run: each libFuzzer target for FUZZ_SECONDS (default 60) seconds
#     (scripts/fuzz_smoke.sh, clang-14, installed here if absent).
# On 2 cores the whole took 37 minutes (2026-12-21), 30 of them the sanitizer build (the figures
# are in docs/reliability.md, "CI"); set FUZZ_SECONDS=0 to skip the fuzzers.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}
start=$(date +%s)

# JAMPACK_QUAD=OFF: the quad cases run in the release suite; in software arithmetic at -O1 under
# ASan they would take a large part of CI's time for code paths the double cases cover.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DJAMPACK_SANITIZE=ON -DJAMPACK_TEST_NATIVE=ON -DJAMPACK_QUAD=OFF \
  -DJAMPACK_BUILD_EXAMPLES=OFF -DJAMPACK_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-asan -j"$jobs"
built=$(date +%s)
ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^(static_concepts|compile_fail_.*|install_and_consume|headers_compile_alone)$'
tested=$(date +%s)
echo "ci_reliability: sanitizer suite built in $((built - start)) s, ran in $((tested - built)) s"

secs=${FUZZ_SECONDS:-60}
if [ "$secs" -gt 0 ]; then
  if ! command -v "${JAMPACK_FUZZ_CXX:-clang++-14}" > /dev/null; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -qq clang-14 libclang-rt-14-dev > /dev/null
  fi
  scripts/fuzz_smoke.sh "$secs" build-fuzz
  echo "ci_reliability: fuzz smoke run took $(($(date +%s) - tested)) s"
fi
echo "ci_reliability: done in $(($(date +%s) - start)) s"
