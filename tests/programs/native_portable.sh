# The native build of each program (-march=native: the SIMD force kernel, FMA contraction) and
# its portable twin (<program>-portable, no -march: the generic loop) agree to the tolerances
# stated here. They cannot agree bit for bit: the kernel sums pairs in another order and fused
# multiply-adds round once where the portable code rounds twice. The tolerances say what a
# user may expect when moving a run between machines (docs/reliability.md, "Determinism").
. "$(dirname "$0")/lib.sh"

# close <what> <key> <native summary> <portable summary> <relative tolerance>
close() {
  local a b
  a=$(value_of "$2" "$3"); b=$(value_of "$2" "$4")
  if [ -n "$a" ] && [ -n "$b" ] && awk -v a="$a" -v b="$b" -v t="$5" \
      'BEGIN { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); if ((b < 0 ? -b : b) > m) m = (b < 0 ? -b : b); exit !(d <= t * m) }'; then
    echo "ok: $1 $2: native $a, portable $b (relative tolerance $5)"
  else
    echo "FAIL: $1 $2: native '$a', portable '$b' differ by more than $5 relative"; failures=$((failures + 1))
  fi
}
# run <name> <program> args...: the native and the portable run, summaries in <name>.native / <name>.portable
run() {
  local name=$1 prog=$2
  shift 2
  "$BIN/$prog" "$@" > "$name.native" 2> /dev/null || { echo "FAIL: $prog $*"; failures=$((failures + 1)); }
  "$BIN/$prog-portable" "$@" > "$name.portable" 2> /dev/null || { echo "FAIL: $prog-portable $*"; failures=$((failures + 1)); }
}

# the two builds run different force loops (else this test compares nothing)
"$BIN/jampack-generate" --N 200 --phi 0.6 --seed 3 --output g.data > /dev/null
run measure jampack-measure --input g.data
check "native kernel is SIMD" "$(value_of kernel measure.native)" 'v == "avx512" || v == "avx2"'
check "portable kernel is the generic loop" "$(value_of kernel measure.portable)" 'v == "generic"'
# forces and stresses of one configuration: round-off of a sum over 467 contacts
for k in energy pressure stress_xz stress_yy Z_NR; do close measure $k measure.native measure.portable 1e-12; done

# random insertion: the same positions up to the rounding of one product
"$BIN/jampack-generate-portable" --N 200 --phi 0.6 --seed 3 --output gp.data > /dev/null
"$BIN/jampack-measure" --input gp.data > measure_gp.txt
for k in energy pressure; do close generate $k measure.native measure_gp.txt 1e-12; done

# AQS at constant volume, 10 steps of 1e-3 on the elastic branch of a packing at phi = 0.70:
# each step converged to max |f| < 1e-14, so the two paths differ by that much
run shear jampack-shear --N 64 --phi 0.7 --dgamma 1e-3 --gamma-max 0.01 --quiet
check "shear steps agree" "$(value_of steps shear.native)" "v == $(value_of steps shear.portable)"
for k in stress_peak window_pressure window_sigma_xz; do close shear $k shear.native shear.portable 1e-10; done

# the jamming search (64 spheres): phi_J agrees to the search's resolution (dphi_min 1e-6)
run jam jampack-jam --N 64 --seed 2 --quiet
close jam phi_J_mean jam.native jam.portable 2e-6

# swap MC (no force kernel; the overlap tests round alike): the same chain, pressure within 4 sigma
run hs jampack-hs --sizes pd --N 256 --phi 0.45 --method swap --sweeps 2000 --seed 2
pn=$(value_of beta_p_over_rho hs.native); pp=$(value_of beta_p_over_rho hs.portable)
en=$(value_of beta_p_over_rho_error hs.native); ep=$(value_of beta_p_over_rho_error hs.portable)
check "hs beta P / rho native $pn, portable $pp (errors $en, $ep)" "$pn" "(v - $pp)^2 <= 16 * ($en^2 + $ep^2)"
finish
