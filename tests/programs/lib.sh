# Helpers for the program tests. $BIN holds the programs, $WORK is a scratch folder.
set -u
BIN=$1
WORK=$2
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0

# expect_fail <regex the message must match> <output file that must not appear or '-'> cmd...
expect_fail() {
  local regex=$1 out=$2
  shift 2
  local err rc
  err=$("$@" 2>&1 >/dev/null)
  rc=$?
  if [ $rc -eq 0 ]; then
    echo "FAIL (exit 0): $*"; failures=$((failures + 1)); return
  fi
  if ! printf '%s' "$err" | grep -Eq -- "$regex"; then
    echo "FAIL (message '$err' lacks /$regex/): $*"; failures=$((failures + 1)); return
  fi
  if [ "$out" != "-" ] && { [ -e "$out" ] || ls "$out".* >/dev/null 2>&1; }; then
    echo "FAIL (left $out behind): $*"; failures=$((failures + 1)); return
  fi
  echo "ok (exit $rc: $err)"
}

# value_of <key> <file with summary lines>
value_of() { sed -n "s/^$1: //p" "$2" | head -n 1; }

# check <description> <awk condition over $v>
check() {
  if awk -v v="$2" "BEGIN { exit !($3) }"; then echo "ok: $1 = $2"; else echo "FAIL: $1 = $2, want $3"; failures=$((failures + 1)); fi
}

# summary_bits <file>: the summary lines without what may differ between equal runs (wall
# times and rates, the thread count)
summary_bits() { grep -Ev '^((sample_[0-9]+_)?wall_s|threads|[a-z_]*_per_second):' "$1"; }
# csv_bits <file>: a CSV without its wall_s and cpu_s columns
csv_bits() {
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) drop[i] = ($i == "wall_s" || $i == "cpu_s")}
    {out = ""; n = 0; for (i = 1; i <= NF; i++) if (!drop[i]) {out = out (n++ ? "," : "") $i}; print out}' "$1"
}

# same_bits <what> <file a> <file b>: bit-identical; summaries (*.txt) and CSVs compared
# without their times
same_bits() {
  local a=$2 b=$3
  case $a in
    *.txt) summary_bits "$a" > "$a.bits"; summary_bits "$b" > "$b.bits"; a=$a.bits; b=$b.bits ;;
    *.csv) csv_bits "$a" > "$a.bits"; csv_bits "$b" > "$b.bits"; a=$a.bits; b=$b.bits ;;
  esac
  if [ -s "$a" ] && cmp -s "$a" "$b"; then echo "ok: $1"; else echo "FAIL: $1 ($a, $b differ)"; failures=$((failures + 1)); fi
}

finish() {
  [ $failures -eq 0 ] && echo "all passed" || echo "$failures failed"
  exit $((failures > 0))
}
