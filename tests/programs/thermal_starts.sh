# jampack-jam from thermal hard-sphere starts as a user runs it: --prepare thermal (Methods i:
# MC at 0.363, LS to a reduced pressure) and --prepare swap (Methods ii: LS to phi_g, the
# EDMD/swap-MC hybrid there; above 0.55 up a ladder of hybrid rungs), each handed to the T = 0 search; the same seed makes the same
# packing twice (a resumed sample relies on it); and the refusals of options that cannot work.
. "$(dirname "$0")/lib.sh"
JAM=$BIN/jampack-jam
quick=(--dphi-min 1e-4 --final-cycle false --quiet)
"$JAM" --sizes bd --N 250 --seed 3 --prepare thermal --until-pressure 30 --growth-rate 1e-2 --mc-sweeps 100 "${quick[@]}" \
  --output t.data > t.txt 2> t.err
check "thermal start exit" $? "v == 0"
check "LS stopped at its reduced pressure" "$(value_of sample_0_hs_beta_p_over_rho t.txt)" "v >= 30 && v < 60"
check "the hard-sphere state is a dense fluid" "$(value_of sample_0_hs_phi t.txt)" "v > 0.55 && v < 0.64"
check "phi_J lies above the hard-sphere state it was searched from" "$(value_of sample_0_phi_J t.txt)" "v > $(value_of sample_0_hs_phi t.txt) && v < 0.70"
check "thermal start converged" "$(value_of status t.txt)" "\"$(value_of status t.txt)\" == \"converged\""
grep -q '^sample_0_hs_status: reached$' t.txt && echo "ok: hs_status reached" || { echo "FAIL: no hs_status reached"; failures=$((failures + 1)); }
"$JAM" --sizes bd --N 250 --seed 3 --prepare thermal --until-pressure 30 --growth-rate 1e-2 --mc-sweeps 100 "${quick[@]}" \
  --output t2.data > t2.txt 2> t2.err
same_bits "the same seed prepares and jams the same packing" t.txt t2.txt
same_bits "the same packing file" t.data t2.data
"$JAM" --sizes pd --N 250 --seed 4 --prepare swap --phi-g 0.50 --hybrid-cycles 10 "${quick[@]}" > s.txt 2> s.err
check "swap start exit" $? "v == 0"
check "equilibrated at phi_g exactly" "$(value_of sample_0_hs_phi s.txt)" "v > 0.5 - 1e-9 && v < 0.5 + 1e-9"
check "swap trials were accepted" "$(value_of sample_0_hs_swap_acceptance s.txt)" "v > 0 && v < 1"
check "phi_g = 0.50 fluid pressure (BMCSL ~ 11.7 for this PD)" "$(value_of sample_0_hs_beta_p_over_rho s.txt)" "v > 10.5 && v < 13"
check "phi_J above phi_g" "$(value_of sample_0_phi_J s.txt)" "v > 0.6 && v < 0.70"
check "swap compresses to phi_g at the slow default rate" "$(value_of hs_growth_rate s.txt)" "v == 1e-3"
"$JAM" --sizes pd --N 250 --seed 4 --prepare swap --phi-g 0.57 --rung-cycles 5 --hybrid-cycles 10 "${quick[@]}" > l.txt 2> l.err
check "ladder start exit" $? "v == 0"
check "two rungs (0.55, 0.56) below phi_g = 0.57" "$(value_of sample_0_hs_rungs l.txt)" "v == 2"
check "swap sweeps: (2 rungs x 5 + 10) cycles x 50" "$(value_of sample_0_hs_swap_sweeps l.txt)" "v == 1000"
check "the ladder ends at phi_g exactly" "$(value_of sample_0_hs_phi l.txt)" "v > 0.57 - 1e-9 && v < 0.57 + 1e-9"
# SIGTERM in the middle of a preparation (the ladder to 0.62 at N = 500 takes minutes) ends the
# run within seconds: status interrupted, exit 3, no packing written
"$JAM" --sizes pd --N 500 --seed 5 --prepare swap --phi-g 0.62 --threads 1 --quiet --output sig.data > sig.txt 2> sig.err &
pid=$!
sleep 3
kill -TERM $pid
t0=$(date +%s)
wait $pid
rc=$?
check "SIGTERM during the swap preparation: exit" $rc "v == 3"
check "... seconds from the signal to the exit" $(( $(date +%s) - t0 )) "v <= 20"
check "... summary status" "$(value_of status sig.txt)" 'v == "interrupted"'
check "... no packing written (0: none)" "$(ls sig.data* 2>/dev/null | wc -l)" "v == 0"
expect_fail "--ladder-step is -0.01" out.data "$JAM" --prepare swap --phi-g 0.6 --ladder-step -0.01 --output out.data
expect_fail "--md-time is 0" out.data "$JAM" --prepare swap --phi-g 0.6 --md-time 0 --output out.data
expect_fail "--prepare swap needs --phi-g" out.data "$JAM" --prepare swap --output out.data
expect_fail "--phi-g is 0.75" out.data "$JAM" --prepare swap --phi-g 0.75 --output out.data
expect_fail "--phi-g is for --prepare swap" out.data "$JAM" --phi-g 0.6 --output out.data
expect_fail "drop --input" out.data "$JAM" --prepare thermal --input t.data --output out.data
expect_fail "--until-pressure is 0.5" out.data "$JAM" --prepare thermal --until-pressure 0.5 --output out.data
expect_fail "--growth-rate is -1" out.data "$JAM" --prepare thermal --growth-rate -1 --output out.data
# a box too small for EDMD's cells (N = 100 PD: width 4.54, fewer than 3 grown largest diameters)
# is said, with both sizes (N = 250, whose box is 3 cells wide, runs since 3 cells are allowed)
expect_fail "box_too_small \(the box, of width 4\.54[0-9]*, holds fewer than 3 cells of the grown largest diameter 1\.5" out.data \
  "$JAM" --sizes pd --N 100 --seed 1 --prepare swap --phi-g 0.55 --output out.data
finish
