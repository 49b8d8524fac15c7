# jampack-generate then jampack-measure, as in the README: the summary lines are present and
# physically sensible, and the file round trip keeps the packing.
. "$(dirname "$0")/lib.sh"

"$BIN/jampack-generate" --dim 3 --sizes bd --N 500 --phi 0.66 --seed 1 --output p.data > gen.txt || { echo "generate failed"; exit 1; }
"$BIN/jampack-measure" --input p.data > m.txt || { echo "measure failed"; exit 1; }
cat m.txt
check "N" "$(value_of N m.txt)" "v == 500"
check "phi" "$(value_of phi m.txt)" "v > 0.6599999 && v < 0.6600001"
check "pressure" "$(value_of pressure m.txt)" "v > 0"
check "Z" "$(value_of Z m.txt)" "v > 2"
for key in energy_per_particle sigma_xz stress_xx stress_yy stress_zz stress_xz Z_NR rattlers mu; do
  [ -n "$(value_of $key m.txt)" ] && echo "ok: $key present" || { echo "FAIL: no $key"; failures=$((failures + 1)); }
done
# the stress trace is -3 P
check "trace" "$(awk '/^stress_(xx|yy|zz):/ {s += $2} /^pressure:/ {p = $2} END {print s + 3 * p}' m.txt)" "v < 1e-12 && v > -1e-12"

"$BIN/jampack-measure" --input p.data --precision long-double --potential hertzian > mh.txt || { echo "measure long double failed"; exit 1; }
check "hertzian pressure" "$(value_of pressure mh.txt)" "v > 0"

# A BD file gets two size classes (the packed kernel where the build has SIMD lanes); long double
# always runs the generic loop: the same energy and pressure to round-off.
echo "kernel: $(value_of kernel m.txt)"
"$BIN/jampack-measure" --input p.data --precision long-double > ml.txt || { echo "measure long double failed"; exit 1; }
[ "$(value_of kernel ml.txt)" = generic ] && echo "ok: long double runs the generic loop" || { echo "FAIL: long double kernel"; failures=$((failures + 1)); }
for key in pressure energy stress_xz; do
  check "$key double vs long double (relative)" \
    "$(awk -v a="$(value_of $key m.txt)" -v b="$(value_of $key ml.txt)" 'BEGIN { d = (a - b) / (b < 0 ? -b : b); print d < 0 ? -d : d }')" "v < 1e-11"
done

# quad (a build with JAMPACK_QUAD): the same observables as long double, to long double's
# round-off, for harmonic and Hertzian (jampack-measure takes quad with every potential); a
# program that takes quad for harmonic only says so for another
if "$BIN/jampack-measure" --help | grep -q "long-double | quad"; then
  "$BIN/jampack-measure" --input p.data --precision quad > mq.txt || { echo "measure quad failed"; exit 1; }
  [ "$(value_of precision mq.txt)" = quad ] && echo "ok: quad" || { echo "FAIL: quad precision line"; failures=$((failures + 1)); }
  for key in pressure energy stress_xz; do
    check "$key long double vs quad (relative)" \
      "$(awk -v a="$(value_of $key ml.txt)" -v b="$(value_of $key mq.txt)" 'BEGIN { d = (a - b) / (b < 0 ? -b : b); print d < 0 ? -d : d }')" "v < 1e-15"
  done
  "$BIN/jampack-measure" --input p.data --precision quad --potential hertzian > hq.txt || { echo "measure Hertzian quad failed"; exit 1; }
  for key in pressure energy stress_xz; do
    check "Hertzian $key long double vs quad (relative)" \
      "$(awk -v a="$(value_of $key mh.txt)" -v b="$(value_of $key hq.txt)" 'BEGIN { d = (a - b) / (b < 0 ? -b : b); print d < 0 ? -d : d }')" "v < 1e-15"
  done
  expect_fail "harmonic potential only" - "$BIN/trace-relaxation" --input p.data --precision quad --potential hertzian --csv t.csv
fi

# 2D polydisperse, extended XYZ
"$BIN/jampack-generate" --dim 2 --sizes pd --N 300 --phi 0.85 --seed 4 --output q.xyz > /dev/null || { echo "generate 2D failed"; exit 1; }
"$BIN/jampack-measure" --input q.xyz > q.txt || { echo "measure 2D failed"; exit 1; }
check "2D phi" "$(value_of phi q.txt)" "v > 0.8499999 && v < 0.8500001"
# a PD file, read without any option, runs the loop a BD file runs (the packed kernel reads
# per-particle diameters where the build has SIMD lanes; the generic loop in both otherwise)
[ "$(value_of kernel q.txt)" = "$(value_of kernel m.txt)" ] && echo "ok: PD runs the BD file's loop ($(value_of kernel q.txt))" || { echo "FAIL: PD kernel $(value_of kernel q.txt), BD $(value_of kernel m.txt)"; failures=$((failures + 1)); }
[ -n "$(value_of sigma_xy q.txt)" ] && echo "ok: 2D reports sigma_xy" || { echo "FAIL: no sigma_xy"; failures=$((failures + 1)); }
finish
