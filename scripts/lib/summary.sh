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
# interrupted run's partial summary is removed and summary_run returns 3.
summary_run() {
  local txt=$1 rc=0
  shift
  "$@" > "$txt.partial" || rc=$?
  if [ "$rc" -eq 3 ] || summary_interrupted "$txt.partial"; then
    rm -f "$txt.partial"
    return 3
  fi
  mv "$txt.partial" "$txt"
}
