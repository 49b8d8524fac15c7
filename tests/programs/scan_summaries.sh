# scripts/lib/summary.sh, which every scan script runs its runs through: a summary appears whole
# when its run ends, an interrupted run (exit 3) leaves none, and a run that another scan is
# working on (its lock held) is skipped, not run twice; once done the lock file is gone. A scan
# whose program is missing stops before any run, naming it, and writes nothing.
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$(dirname "$0")/lib.sh"
. "$root/scripts/lib/summary.sh"
run_once() { echo started >> "$2"; sleep "$1"; echo "status: converged"; }
summary_run a.txt run_once 3 starts.log &
for _ in $(seq 100); do [ -e starts.log ] && break; sleep 0.1; done  # the first run holds its lock
check "the running run's summary not there yet" "$([ -e a.txt ] && echo 1 || echo 0)" "v == 0"
summary_run a.txt run_once 0 starts.log
check "a second scan skips the held run (status 4)" $? "v == 4"
check "second scan's line" "$(summary_not_run 4 'phi 0.68 s1')" "v == \"phi 0.68 s1: running in another process, skipped here\""
wait
check "the run started once" "$(wc -l < starts.log)" "v == 1"
check "its summary whole" "$(cat a.txt)" "v == \"status: converged\""
check "no lock file left" "$([ -e a.txt.lock ] && echo 1 || echo 0)" "v == 0"
summary_done a.txt
check "summary_done after the run" $? "v == 0"
summary_run b.txt bash -c 'echo "status: interrupted"; exit 3'
check "an interrupted run returns 3" $? "v == 3"
check "and leaves no summary" "$([ -e b.txt ] || [ -e b.txt.partial ] && echo 1 || echo 0)" "v == 0"
check "its line" "$(summary_not_run 3 'P 1e-3 seed=2')" "v ~ /interrupted, no summary/"
summary_run c.txt bash -c 'echo "status: failed"; exit 1'
check "a failed run is a result (status 0, summary kept)" "$? $(cat c.txt)" "v == \"0 status: failed\""
touch p_s1.data
BIN="$PWD/nobin" bash "$root/scripts/reproduce/rescale_scan.sh" "$PWD/scan" "0.68" "$PWD/p_s1.data" > miss.out 2> miss.err
check "a scan without its program exits 2" $? "v == 2"
check "... naming it" "$(cat miss.err)" "v ~ /no program .*nobin\/jampack-shear/"
check "... before any run (no output folder)" "$([ -e scan ] && echo 1 || echo 0)" "v == 0"
finish
