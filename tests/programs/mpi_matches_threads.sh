# jampack-jam over 2 MPI ranks against the same run on 2 threads (issue 13), once with the
# equation of state and once with mechanical annealing (4 samples of 64 BD spheres each): every
# per-sample summary line (sample_* keys, wall times aside), the equation-of-state CSV and each
# sample's packings are the same bits. Rank 0 alone reports: one summary (with `ranks: 2`, so the samples
# really went over the ranks and were not run twice), one progress line per sample.
#   mpi_matches_threads.sh BIN WORK MPIEXEC [MPIEXEC FLAGS...]
# Exits 77 (CTest's SKIP_RETURN_CODE) with a message when the build has no MPI (MPIEXEC empty)
# or MPIEXEC is not installed.
. "$(dirname "$0")/lib.sh"
MPIEXEC=${3:-}
MPI_FLAGS=("${@:4}")
if [ -z "$MPIEXEC" ]; then
  echo "SKIP: this build has no MPI (JAMPACK_MPI is OFF; apt-get install libboost-mpi-dev openmpi-bin and reconfigure)"
  exit 77
fi
if ! command -v "$MPIEXEC" > /dev/null 2>&1; then
  echo "SKIP: the MPI launcher '$MPIEXEC' is not installed (apt-get install openmpi-bin)"
  exit 77
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root

# per_sample <summary>: its sample_* lines but the wall times
per_sample() { grep -E '^sample_[0-9]+_' "$1" | grep -Ev '^sample_[0-9]+_wall_s:'; }

# compare <tag> <lines per sample> <files written per sample, as name_K.data with K for k> <options...>:
# the options with --threads 2 in <tag>/threads, under mpirun -np 2 with --threads 1 in <tag>/mpi
compare() {
  local tag=$1 lines=$2 files=$3
  shift 3
  mkdir -p "$tag/threads" "$tag/mpi"
  (cd "$tag/threads" && "$BIN/jampack-jam" --samples 4 "$@" --threads 2 --quiet > summary.txt 2> err.txt) ||
    { echo "FAIL: $tag: the threaded run exited $?: $(cat "$tag/threads/err.txt")"; failures=$((failures + 1)); }
  (cd "$tag/mpi" && "$MPIEXEC" "${MPI_FLAGS[@]}" "$BIN/jampack-jam" --samples 4 "$@" --threads 1 > summary.txt 2> err.txt) ||
    { echo "FAIL: $tag: the MPI run exited $?: $(cat "$tag/mpi/err.txt")"; failures=$((failures + 1)); }
  per_sample "$tag/threads/summary.txt" > "$tag/threads/samples.txt"
  per_sample "$tag/mpi/summary.txt" > "$tag/mpi/samples.txt"
  check "$tag: per-sample summary lines of the threaded run" "$(wc -l < "$tag/threads/samples.txt")" "v == 4 * $lines"
  if cmp -s "$tag/threads/samples.txt" "$tag/mpi/samples.txt"; then
    echo "ok: $tag: the $(wc -l < "$tag/mpi/samples.txt") per-sample summary lines are the same bits over 2 ranks and on 2 threads"
  else
    echo "FAIL: $tag: per-sample summary lines differ:"; diff "$tag/threads/samples.txt" "$tag/mpi/samples.txt" | head -20
    failures=$((failures + 1))
  fi
  check "$tag: status of the MPI run" "$(value_of status "$tag/mpi/summary.txt")" 'v == "converged"'
  for s in 0 1 2 3; do
    for f in $files; do same_bits "$tag: ${f/K/$s} of sample $s" "$tag/threads/${f/K/$s}" "$tag/mpi/${f/K/$s}"; done
  done
  check "$tag: summaries printed by the MPI run (rank 0 alone)" "$(grep -c '^samples:' "$tag/mpi/summary.txt")" "v == 1"
  check "$tag: ranks in the MPI run's summary" "$(value_of ranks "$tag/mpi/summary.txt")" "v == 2"
  check "$tag: progress lines of the MPI run (one a sample, rank 0 alone)" "$(grep -c 'sample [0-9] done' "$tag/mpi/err.txt")" "v == 4"
}

search=(--N 64 --phi 0.6 --seed 21 --dphi-min 1e-4 --final-cycle 0)
compare eos 4 "j_K.data" "${search[@]}" --eos-to 0.70 --eos-step 0.02 --csv e.csv --output j.data
same_bits "eos: the EOS CSV (written by rank 0)" eos/threads/e.csv eos/mpi/e.csv
compare anneal 11 "j_K.data a_K.data" "${search[@]}" --anneal-phi 0.645 --anneal-amplitude 0.02 --anneal-cycles 2 \
  --anneal-dgamma 2e-3 --output j.data --output-annealed a.data
finish
