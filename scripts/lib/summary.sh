# Sourced by the scan scripts (scripts/reproduce.sh, scripts/reproduce/*.sh): one run's summary
# appears whole when the run ends, and only when it ran to its end. A run stopped by a signal
# (exit 3, `status: interrupted`, checkpoint written) leaves no summary, so a rerun of the scan
# runs it again instead of counting it done.

# summary_interrupted <file>: the summary says a signal stopped the run (any sample of it)
summary_interrupted() {
  grep -Eq '^(sample_[0-9]+_)?status: interrupted' "$1"
}

# summary_done <summary.txt>: the run has a summary, and it is not one of an interrupted run
summary_done() {
  [ -s "$1" ] && ! summary_interrupted "$1"
}

# summary_run <summary.txt> cmd...: runs cmd with its stdout to <summary.txt>.partial, renamed to
# <summary.txt> when cmd ends (whatever its status: a converged or failed run is a result); an
# interrupted run's partial summary is removed and summary_run returns 3. The run holds a lock
# (flock on <summary.txt>.lock, inherited by cmd) while it works: a second scan over the same
# folder (more JOBS, another session) skips it (returns 4) instead of running it twice.
summary_run() {
  local txt=$1 rc=0 lock
  shift
  exec {lock}>> "$txt.lock"
  if ! flock -n "$lock"; then
    exec {lock}>&-
    return 4
  fi
  if summary_done "$txt"; then  # finished by another scan between its test and this lock
    exec {lock}>&-
    return 0
  fi
  "$@" > "$txt.partial" || rc=$?
  if [ "$rc" -eq 3 ] || summary_interrupted "$txt.partial"; then
    rm -f "$txt.partial" "$txt.lock"
    exec {lock}>&-
    return 3
  fi
  mv "$txt.partial" "$txt"
  rm -f "$txt.lock"
  exec {lock}>&-
}

# summary_not_run <summary_run's status> <what>: the line a scan prints for a run it did not finish
summary_not_run() {
  if [ "$1" -eq 4 ]; then echo "$2: running in another process, skipped here"
  else echo "$2: interrupted, no summary (rerun the scan to run it again)"; fi
}

# require_programs <bin dir> <program>...: exits 2 naming the first program that is missing, before
# any run (without it every run of a scan fails at once and leaves an empty summary behind)
require_programs() {
  local dir=$1 p
  shift
  for p in "$@"; do
    [ -x "$dir/$p" ] || { echo "${0##*/}: no program $dir/$p (build it, or point BIN at the folder that has it)" >&2; exit 2; }
  done
}
