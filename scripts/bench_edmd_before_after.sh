#!/usr/bin/env bash
# EDMD and swap-MC benchmark (bench/hard_sphere/bench_edmd.cpp) before and after: the same
# benchmark source compiled against the headers of an earlier commit and against the working
# tree, with the flags of the benchmark build (-O3 -DNDEBUG -march=native), then run back to
# back (old binary first, then new) on this machine. Prints the CPU, the date and the load
# before each run, and writes both outputs as JSON into the output directory.
#
#   scripts/bench_edmd_before_after.sh [old-commit (86f41b5)] [benchmark filter (.)] [out dir (bench-edmd-out)] [filter of the old run (the same)]
#
# Needs a C++20 compiler, Eigen 3.4 and Google Benchmark (the README's apt-get line).
set -euo pipefail
old=${1:-86f41b5}
filter=${2:-.}
out=${3:-bench-edmd-out}
old_filter=${4:-$filter}
root=$(git rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
git -C "$root" archive "$old" include | tar -x -C "$work"
flags=(-std=gnu++20 -O3 -DNDEBUG -march=native -isystem /usr/include/eigen3)
echo "building the benchmark against $old and against the working tree"
c++ "${flags[@]}" -I"$work/include" "$root/bench/hard_sphere/bench_edmd.cpp" -o "$work/bench_old" -lbenchmark -lpthread
c++ "${flags[@]}" -I"$root/include" "$root/bench/hard_sphere/bench_edmd.cpp" -o "$work/bench_new" -lbenchmark -lpthread
for which in old new; do
  echo "== $which ($([ $which = old ] && echo "$old" || echo "working tree")): $(lscpu | grep 'Model name' | sed 's/  */ /g'); $(date -u '+%Y-%m-%d %H:%M UTC'); load $(cut -d' ' -f1-3 /proc/loadavg)"
  f=$filter
  [ $which = old ] && f=$old_filter
  "$work/bench_$which" --benchmark_filter="$f" --benchmark_out="$out/$which.json" --benchmark_out_format=json
done
echo "JSON: $out/old.json $out/new.json"
