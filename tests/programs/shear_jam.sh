# Small successful runs of jampack-shear (uniform and cyclic) and jampack-jam: exit 0, the
# summary keys scripts read, values that agree with each other and with the CSV, one CSV row a
# step (plus the relaxed start, step 0), and a final configuration jampack-measure can read.
. "$(dirname "$0")/lib.sh"
SH="$BIN/jampack-shear"
JAM="$BIN/jampack-jam"

# column_of <csv> <name>: the column number of a header name (0 if absent)
column_of() { awk -F, -v name="$2" 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == name) c = i} END {print c + 0}' "$1"; }

# presence of every key a script reads: key_present <file> <key>...
keys_present() {
  local file=$1
  shift
  for key in "$@"; do
    [ -n "$(value_of "$key" "$file")" ] && echo "ok: $key present" || { echo "FAIL: no $key in $file"; failures=$((failures + 1)); }
  done
}

# ---- uniform shear: 5 steps of 1e-3 at phi = 0.7
"$SH" --N 64 --phi 0.7 --dgamma 1e-3 --gamma-max 0.005 --csv s.csv --output s.data > s.txt
check "jampack-shear exit" $? "v == 0"
keys_present s.txt gamma phi pressure sigma_xz mu Z_NR steps force_evals max_force wall_s status
check "gamma" "$(value_of gamma s.txt)" "v > 0.004999999999 && v < 0.005000000001"
check "phi" "$(value_of phi s.txt)" "v > 0.6999999999 && v < 0.7000000001"
check "pressure" "$(value_of pressure s.txt)" "v > 0"
check "Z_NR" "$(value_of Z_NR s.txt)" "v >= 6"
check "steps" "$(value_of steps s.txt)" "v == 5"
check "force_evals" "$(value_of force_evals s.txt)" "v > 5"
check "max_force" "$(value_of max_force s.txt)" "v > 0 && v <= 1e-14"
check "wall_s" "$(value_of wall_s s.txt)" "v >= 0"
check "status" "$(value_of status s.txt | sed 's/^converged$/1/')" "v == 1"
# mu is sigma_xz / P
check "mu - sigma_xz / P" "$(awk '/^mu:/ {m = $2} /^sigma_xz:/ {s = $2} /^pressure:/ {p = $2} END {print m - s / p}' s.txt)" \
  "v < 1e-12 && v > -1e-12"
# the CSV: a header, step 0 (the relaxed start) and one row a step, all converged, every row as
# wide as the header, the strain going up by dgamma, the last row the summary's state
check "CSV rows" "$(($(wc -l < s.csv) - 1))" "v == 6"
check "CSV widths" "$(awk -F, 'NR == 1 {n = NF} NF != n {bad++} END {print bad + 0}' s.csv)" "v == 0"
# columns by name: the CSV may gain columns
col() { column_of s.csv "$1"; }
check "CSV has step, gamma, shear_stress, status" "$(col step) $(col gamma) $(col shear_stress) $(col status)" "v !~ /(^| )0( |$)/"
check "CSV status" "$(awk -F, -v c="$(col status)" 'NR > 1 && $c != "converged" {bad++} END {print bad + 0}' s.csv)" "v == 0"
check "CSV steps 0..5" "$(awk -F, -v c="$(col step)" 'NR > 1 && $c != NR - 2 {bad++} END {print bad + 0}' s.csv)" "v == 0"
check "CSV strains k dgamma" \
  "$(awk -F, -v k="$(col step)" -v g="$(col gamma)" 'NR > 1 {d = $g - 0.001 * $k; if (d > 1e-15 || d < -1e-15) bad++} END {print bad + 0}' s.csv)" "v == 0"
check "CSV last shear_stress = sigma_xz" \
  "$(awk -F, -v c="$(col shear_stress)" -v s="$(value_of sigma_xz s.txt)" 'END {print ($c - s) / s}' s.csv)" \
  "v < 1e-12 && v > -1e-12"
# the final configuration reads back at the same packing fraction and shear stress
"$BIN/jampack-measure" --input s.data > sm.txt
check "jampack-measure exit" $? "v == 0"
check "measured phi" "$(value_of phi sm.txt)" "v > 0.6999999999 && v < 0.7000000001"
check "measured sigma_xz / summary" "$(awk -v a="$(value_of sigma_xz sm.txt)" -v b="$(value_of sigma_xz s.txt)" 'BEGIN {print a / b - 1}')" \
  "v < 1e-6 && v > -1e-6"

# ---- --rescale-phi: the sheared packing decompressed, kept and compressed before the first
# relaxation. Kept at its own phi the relaxed start is the file's state (jampack-measure's
# pressure); at 0.60, far below phi_J, it relaxes to zero energy and pressure (no contact
# network); compressed to 0.72 its pressure rises above the one at 0.70.
step0() { awk -F, -v c="$(column_of "$1" "$2")" 'NR == 2 {print $c}' "$1"; }
for phi in 0.7 0.6 0.72; do
  "$SH" --input s.data --rescale-phi $phi --dgamma 1e-3 --gamma-max 0.002 --quiet --csv r$phi.csv > r$phi.txt
  check "rescale-phi $phi exit" $? "v == 0"
  check "rescale-phi $phi: phi_initial" "$(value_of phi_initial r$phi.txt)" "v > $phi - 1e-12 && v < $phi + 1e-12"
done
check "rescale-phi 0.7: relaxed start = measured pressure" "$(awk -v a="$(step0 r0.7.csv pressure)" -v b="$(value_of pressure sm.txt)" 'BEGIN {print a / b - 1}')" \
  "v < 1e-6 && v > -1e-6"
check "rescale-phi 0.6: E/N of the relaxed start" "$(step0 r0.6.csv energy_per_particle)" "v == 0"
check "rescale-phi 0.6: P of the relaxed start" "$(step0 r0.6.csv pressure)" "v == 0"
check "rescale-phi 0.72: P above the one at 0.70" "$(awk -v a="$(step0 r0.72.csv pressure)" -v b="$(value_of pressure sm.txt)" 'BEGIN {print a / b}')" "v > 1.1"

# ---- cyclic shear of small amplitude: reversible, absorbed after the first cycle (a fresh
# quench is fragile: at 2e-4 this packing already rearranges as a whole)
"$SH" --N 64 --phi 0.7 --dgamma 2.5e-5 --cyclic-amplitude 1e-4 --cycles 3 --csv c.csv > c.txt
check "cyclic exit" $? "v == 0"
keys_present c.txt cycles absorbing_cycle last_cycle_displacement
check "absorbing_cycle" "$(value_of absorbing_cycle c.txt)" "v == 1"
check "cycles (stops when absorbed)" "$(value_of cycles c.txt)" "v == 1"
check "cyclic steps" "$(value_of steps c.txt)" "v == 16"
check "cyclic CSV rows" "$(($(wc -l < c.csv) - 1))" "v == 17"
check "cyclic back at gamma 0" "$(value_of gamma c.txt)" "v == 0"

# ---- constant pressure: P stays at P* = 1e-3 in every row while phi moves
"$SH" --N 64 --phi 0.7 --ensemble pressure --pressure 1e-3 --dgamma 1e-3 --gamma-max 0.005 --csv p.csv > p.txt
check "constant-pressure exit" $? "v == 0"
check "constant-pressure status" "$(value_of status p.txt | sed 's/^converged$/1/')" "v == 1"
check "constant-pressure pressure" "$(value_of pressure p.txt)" "v > 0.9999e-3 && v < 1.0001e-3"
check "constant-pressure CSV rows" "$(($(wc -l < p.csv) - 1))" "v == 6"
check "constant-pressure CSV P within 1e-4 of P*" \
  "$(awk -F, -v c="$(column_of p.csv pressure)" 'NR > 1 {d = $c / 1e-3 - 1; if (d > 1e-4 || d < -1e-4) bad++} END {print bad + 0}' p.csv)" "v == 0"
check "constant-pressure phi moved from 0.7" "$(value_of phi p.txt)" "v < 0.69 || v > 0.71"
# the steady-state window is reported whether or not it passed the drift test: its phi is the
# mean of the CSV's phi over gamma >= steady_from
"$SH" --N 64 --phi 0.7 --ensemble pressure --pressure 1e-3 --dgamma 1e-3 --gamma-max 0.012 --csv w.csv > w.txt
keys_present w.txt steady_state steady_from window_phi window_phi_sem window_phi_drift window_mu window_sigma_xz
check "window_phi = mean phi over the window" "$(awk -F, -v c="$(column_of w.csv phi)" -v g0="$(value_of steady_from w.txt)" \
  -v w="$(value_of window_phi w.txt)" 'NR > 1 && $2 >= g0 {s += $c; n++} END {print s / n - w}' w.csv)" "v < 1e-12 && v > -1e-12"

# ---- jamming densities: two 2D samples
"$JAM" --N 32 --dim 2 --phi 0.8 --samples 2 --threads 2 --dphi-min 1e-5 --final-cycle false > j.txt 2> j.err
check "jampack-jam exit" $? "v == 0"
keys_present j.txt phi_J_mean phi_J_sem samples status sample_0_phi_J sample_1_phi_J
check "samples" "$(value_of samples j.txt)" "v == 2"
check "status" "$(value_of status j.txt | sed 's/^converged$/1/')" "v == 1"
check "phi_J_mean (2D BD, N = 32)" "$(value_of phi_J_mean j.txt)" "v > 0.78 && v < 0.88"
# mean and standard error of two samples: (a + b) / 2 and |a - b| / 2
a=$(value_of sample_0_phi_J j.txt)
b=$(value_of sample_1_phi_J j.txt)
check "phi_J_mean = (a + b) / 2" "$(awk -v a="$a" -v b="$b" -v m="$(value_of phi_J_mean j.txt)" 'BEGIN {print m - (a + b) / 2}')" \
  "v < 1e-12 && v > -1e-12"
check "phi_J_sem = |a - b| / 2" "$(awk -v a="$a" -v b="$b" -v s="$(value_of phi_J_sem j.txt)" 'BEGIN {d = (a - b) / 2; if (d < 0) d = -d; print s - d}')" \
  "v < 1e-12 && v > -1e-12"

# ---- one sample and its equation of state: one CSV row a compression step up to --eos-to
"$JAM" --N 32 --dim 2 --phi 0.8 --dphi-min 1e-5 --final-cycle false --eos-to 0.9 --eos-step 0.01 --csv eos.csv > e.txt 2> e.err
check "jampack-jam --eos-to exit" $? "v == 0"
phij=$(value_of sample_0_phi_J e.txt)
check "EOS rows = ceil((0.9 - phi_J) / 0.01)" \
  "$(awk -v p="$phij" -v n="$(($(wc -l < eos.csv) - 1))" 'BEGIN {k = int((0.9 - p) / 0.01); if (k * 0.01 < 0.9 - p - 1e-9) k++; print n - k}')" "v == 0"
phi_c=$(column_of eos.csv phi)
p_c=$(column_of eos.csv pressure)
check "EOS columns phi, pressure" "$phi_c $p_c" "v !~ /(^| )0( |$)/"
check "EOS last phi" "$(awk -F, -v c="$phi_c" 'END {print $c}' eos.csv)" "v > 0.8999999999 && v < 0.9000000001"
# compression steps of 0.01 are large enough to rearrange the packing, so P need not rise at
# every step; it is positive everywhere above phi_J and well above its first value at the end
check "EOS pressure > 0" "$(awk -F, -v c="$p_c" 'NR > 1 && $c <= 0 {bad++} END {print bad + 0}' eos.csv)" "v == 0"
check "EOS P(0.9) / P(first)" "$(awk -F, -v c="$p_c" 'NR == 2 {p = $c} END {print $c / p}' eos.csv)" "v > 3"

# ---- --from-phi-j: the EOS of a packing already at its phi_J (a search's --output), no second
# search: phi_J is the file's own packing fraction, one minimization checks it is unjammed there,
# and the compression starts from it; the compressed end (jammed) is refused as a phi_J
"$JAM" --N 32 --dim 2 --phi 0.8 --dphi-min 1e-5 --final-cycle false --output pj.data > pj.txt 2> pj.err
"$JAM" --input pj.data --from-phi-j --eos-to 0.9 --eos-step 0.01 --csv fe.csv --output fe.data > fe.txt 2> fe.err
check "jampack-jam --from-phi-j exit" $? "v == 0"
check "phi_J of --from-phi-j - phi_J of the search that wrote the file" \
  "$(awk -v a="$(value_of phi_J_mean fe.txt)" -v b="$(value_of phi_J_mean pj.txt)" 'BEGIN {print a - b}')" "v < 1e-12 && v > -1e-12"
check "--from-phi-j: minimizations before the EOS (one, no search)" "$(value_of sample_0_minimizations fe.txt)" "v == 1"
phij=$(value_of phi_J_mean fe.txt)
check "--from-phi-j EOS rows = ceil((0.9 - phi_J) / 0.01)" \
  "$(awk -v p="$phij" -v n="$(($(wc -l < fe.csv) - 1))" 'BEGIN {k = int((0.9 - p) / 0.01); if (k * 0.01 < 0.9 - p - 1e-9) k++; print n - k}')" "v == 0"
check "--from-phi-j EOS pressure > 0 above phi_J" "$(awk -F, -v c="$p_c" 'NR > 1 && $c <= 0 {bad++} END {print bad + 0}' fe.csv)" "v == 0"
expect_fail "it is jammed there, not at its phi_J" fj.csv "$JAM" --input fe.data --from-phi-j --eos-to 0.95 --csv fj.csv
finish
