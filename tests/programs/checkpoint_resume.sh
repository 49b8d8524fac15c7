# Checkpoint and resume of the long protocols, as a user meets them: a jamming search
# (jampack-jam), a mechanical annealing by cyclic shear (jampack-jam --anneal-phi) and a uniform
# shear at constant pressure (jampack-shear --ensemble pressure) are each killed with SIGKILL at
# 5 random moments, every run resuming from the checkpoint the killed one left; the final
# outputs (summary, CSV, packings) must be the bits of a run that was never interrupted and
# wrote no checkpoint (wall and CPU times aside). Then SIGTERM and SIGINT: checkpoint and
# summary written, status `interrupted`, exit 3, no output file, and the resumed run's bits
# (jampack-shear, and jampack-jam with 2 samples on 2 threads); and the refusal of a checkpoint
# for other options, another program, another N, one cut short and one damaged.
. "$(dirname "$0")/lib.sh"
JAM="$BIN/jampack-jam"
SH="$BIN/jampack-shear"

# same_outputs <what> <dir a> <dir b> <files...>: summary.txt and every file bit-identical
same_outputs() {
  local what=$1 a=$2 b=$3 f
  shift 3
  for f in summary.txt "$@"; do same_bits "$what: $f" "$a/$f" "$b/$f"; done
}

now() { date +%s.%N; }

# where a checkpoint stands: value_in <checkpoint> <key> (a value is the line after its key)
value_in() { awk -v k="$2" 'p {print; exit} $1 == k {p = 1}' "$1"; }
standing() {
  if [ "$(value_in "$1" program)" = jampack-shear ]; then
    echo "step $(value_in "$1" shear.step)"
  else
    echo "stage $(value_in "$1" stage), search minimizations $(value_in "$1" search.result.minimizations), compression steps $(value_in "$1" annealing.compression.steps), cyclic steps $(value_in "$1" annealing.shear.step), annealed search minimizations $(value_in "$1" annealing.search.result.minimizations)"
  fi
}

# kill_chain <dir> <seconds of an uninterrupted run> <program> <args...>: in <dir>, runs the
# command with a checkpoint written every step, kills it with SIGKILL after a random delay,
# resumes (from the checkpoint if there is one yet), 5 kills in all; the sixth run finishes.
# The kills fall at 5 random moments of the run's own time, sorted, between 5% and 90% of the
# uninterrupted run (a resumed run skips what is done, so the moments spread over all stages).
# A run that ended before its kill does not count: the chain starts again from nothing.
kill_chain() {
  local dir=$1 t=$2
  shift 2
  mkdir -p "$dir"
  local kills=0 tries=0 delay rc resume
  local -a delays
  read -r -a delays <<< "$(awk -v seed="$RANDOM" -v t="$t" 'BEGIN {srand(seed)
    for (i = 1; i <= 5; i++) {v = 0.05 + 0.85 * rand(); for (j = i; j > 1 && m[j - 1] > v; j--) m[j] = m[j - 1]; m[j] = v}
    prev = 0; for (i = 1; i <= 5; i++) {d = m[i] - prev; if (d < 0.02) d = 0.02; printf "%.3f ", d * t; prev = m[i]}}')"
  while [ $kills -lt 5 ] && [ $tries -lt 30 ]; do
    tries=$((tries + 1))
    resume=()
    [ -e "$dir/ck" ] && resume=(--resume ck)
    delay=${delays[$kills]}
    (cd "$dir" && exec "$@" --checkpoint ck --checkpoint-every-steps 1 "${resume[@]}" > summary.txt 2> err.txt) &
    local pid=$!
    sleep "$delay"
    kill -KILL $pid 2> /dev/null
    wait $pid
    rc=$?
    if [ $rc -eq 137 ]; then
      kills=$((kills + 1))
      echo "  kill $kills after $delay s: $([ -e "$dir/ck" ] && standing "$dir/ck" || echo "before the first checkpoint")"
    else
      echo "  run ended (exit $rc) before its kill at $delay s: the chain starts again"
      kills=0
      rm -f "$dir"/*
    fi
  done
  local resume_last=()
  [ -e "$dir/ck" ] && resume_last=(--resume ck)
  (cd "$dir" && "$@" --checkpoint ck "${resume_last[@]}" > summary.txt 2> err.txt)
  rc=$?
  check "$dir: resumed run exit after $kills kills" "$rc" "v == 0"
  check "$dir: kills" "$kills" "v >= 5"
}

# reference <dir> <program> <args...>: the uninterrupted run, without any checkpoint; sets T
reference() {
  local dir=$1
  shift
  mkdir -p "$dir"
  local t0
  t0=$(now)
  (cd "$dir" && "$@" > summary.txt 2> err.txt)
  check "$dir: exit" $? "v == 0"
  T=$(awk -v a="$t0" -v b="$(now)" 'BEGIN {print b - a}')
  echo "  $dir: $T s uninterrupted"
}

# ---- jamming search
JAM_SEARCH=("$JAM" --N 64 --phi 0.6 --seed 5 --dphi-min 1e-5 --final-cycle false --output out.data)
reference search_ref "${JAM_SEARCH[@]}"
kill_chain search "$T" "${JAM_SEARCH[@]}"
same_outputs "jamming search killed 5 times" search_ref search out.data

# ---- mechanical annealing: the search, the compression to 0.645, cycles of A = 0.02, the search
ANNEAL=("$JAM" --N 48 --phi 0.62 --seed 2 --dphi-min 1e-5 --final-cycle false --anneal-phi 0.645 --anneal-amplitude 0.02
        --anneal-dgamma 2e-3 --anneal-cycles 4 --output out.data --output-annealed annealed.data)
reference anneal_ref "${ANNEAL[@]}"
check "annealing ran cycles" "$(value_of sample_0_anneal_cycles anneal_ref/summary.txt)" "v >= 1"
kill_chain anneal "$T" "${ANNEAL[@]}"
same_outputs "mechanical annealing killed 5 times" anneal_ref anneal out.data annealed.data

# ---- uniform shear at constant pressure
P_BASE=(--phi 0.7 --seed 3 --ensemble pressure --dgamma 1e-3 --gamma-max 0.15)
PRESSURE=("$SH" --N 64 --pressure 1e-3 "${P_BASE[@]}" --csv p.csv --output out.data)
reference pressure_ref "${PRESSURE[@]}"
kill_chain pressure "$T" "${PRESSURE[@]}"
same_outputs "constant-pressure AQS killed 5 times" pressure_ref pressure p.csv out.data

# ---- SIGTERM and SIGINT: checkpoint and summary, status interrupted, exit 3, no outputs
for sig in TERM INT; do
  dir=sig_$sig
  mkdir -p $dir
  (cd $dir && exec "${PRESSURE[@]}" --checkpoint ck --checkpoint-every 1000 > summary.txt 2> err.txt) &
  pid=$!
  sleep "$(awk -v t="$T" 'BEGIN {print 0.4 * t}')"
  kill -$sig $pid
  wait $pid
  check "SIG$sig: exit 3" $? "v == 3"
  check "SIG$sig: status interrupted" "$(value_of status $dir/summary.txt)" "v == \"interrupted\""
  check "SIG$sig: checkpoint written" "$([ -s $dir/ck ] && echo 1 || echo 0)" "v == 1"
  check "SIG$sig: no CSV, no packing, no partial file" "$(ls $dir | grep -Ec 'p\.csv|out\.data|partial')" "v == 0"
  (cd $dir && "${PRESSURE[@]}" --resume ck > summary.txt 2> err.txt)
  check "SIG$sig: resumed exit" $? "v == 0"
  same_outputs "SIG$sig then resumed" pressure_ref $dir p.csv out.data
done

# ---- jampack-jam, 2 samples on 2 threads: SIGTERM, one checkpoint a sample, resumed
JAM2=("$JAM" --N 64 --phi 0.6 --seed 5 --dphi-min 1e-5 --final-cycle false --samples 2 --threads 2 --output out.data)
reference jam2_ref "${JAM2[@]}"
mkdir -p jam2
(cd jam2 && exec "${JAM2[@]}" --checkpoint ck --checkpoint-every-steps 1 > summary.txt 2> err.txt) &
pid=$!
sleep "$(awk -v t="$T" 'BEGIN {print 0.4 * t}')"
kill -TERM $pid
wait $pid
check "jampack-jam SIGTERM: exit 3" $? "v == 3"
check "jampack-jam SIGTERM: status interrupted" "$(value_of status jam2/summary.txt)" "v == \"interrupted\""
check "jampack-jam SIGTERM: a checkpoint a sample" "$(ls jam2 | grep -Ec '^ck_[01]$')" "v == 2"
(cd jam2 && "${JAM2[@]}" --resume ck > summary.txt 2> err.txt)
check "jampack-jam resumed exit" $? "v == 0"
same_outputs "jampack-jam (2 samples) SIGTERM then resumed" jam2_ref jam2 out_0.data out_1.data

# ---- refusals, each naming what differs; nothing written
cd pressure
expect_fail "option.pressure = 0.001; this run has option.pressure = 0.002" out2.data \
  "$SH" --N 64 --pressure 2e-3 "${P_BASE[@]}" --output out2.data --resume ck
expect_fail "is for N = 64; this run has N = 32" out2.data "$SH" --N 32 --pressure 1e-3 "${P_BASE[@]}" --output out2.data --resume ck
expect_fail "program = jampack-shear; this run has program = jampack-jam" out2.data \
  "$JAM" --N 64 --phi 0.7 --seed 3 --output out2.data --resume ck
expect_fail "protocol = aqs_uniform; this run has protocol = aqs_cyclic" out2.data \
  "$SH" --N 64 --pressure 1e-3 "${P_BASE[@]}" --cyclic-amplitude 0.01 --output out2.data --resume ck
head -c $(($(wc -c < ck) / 2)) ck > cut.ck
expect_fail "'cut.ck' is truncated" out2.data "$SH" --N 64 --pressure 1e-3 "${P_BASE[@]}" --output out2.data --resume cut.ck
sed '5s/./#/' ck > bad.ck
expect_fail "'bad.ck' is corrupt: its checksum does not match" out2.data \
  "$SH" --N 64 --pressure 1e-3 "${P_BASE[@]}" --output out2.data --resume bad.ck
expect_fail "cannot read checkpoint 'none.ck'" out2.data "$SH" --N 64 --pressure 1e-3 "${P_BASE[@]}" --output out2.data --resume none.ck
cd ../anneal
expect_fail "is for option.anneal-phi = 0.645; this run has no --anneal-phi" out2.data \
  "$JAM" --N 48 --phi 0.62 --seed 2 --dphi-min 1e-5 --final-cycle false --anneal-amplitude 0.02 --anneal-dgamma 2e-3 --anneal-cycles 4 \
  --output out2.data --resume ck
cd ..
finish
