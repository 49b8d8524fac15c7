# jampack-hs as a user runs it: the reduced pressure of EDMD and of swap MC against BMCSL at
# phi = 0.30, an LS compression that stops at its pressure, the file it writes read back by
# jampack-jam as a start, and bad input.
. "$(dirname "$0")/lib.sh"
HS=$BIN/jampack-hs
"$HS" --sizes mono --N 500 --phi 0.30 --method edmd --time 20 --seed 3 > e.txt 2> e.err
check "jampack-hs edmd exit" $? "v == 0"
check "EDMD beta P / rho against BMCSL (within 3%)" "$(value_of beta_p_over_rho e.txt)" "v > 0.97 * $(value_of bmcsl e.txt) && v < 1.03 * $(value_of bmcsl e.txt)"
check "EDMD never overlaps" "$(value_of min_gap_ratio e.txt)" "v >= 1 - 1e-12"
"$HS" --sizes bd --N 500 --phi 0.30 --method swap --sweeps 400 --seed 4 > s.txt 2> s.err
check "jampack-hs swap exit" $? "v == 0"
check "swap MC beta P / rho against BMCSL (within 5%)" "$(value_of beta_p_over_rho s.txt)" "v > 0.95 * $(value_of bmcsl s.txt) && v < 1.05 * $(value_of bmcsl s.txt)"
check "swap acceptance" "$(value_of swap_acceptance s.txt)" "v > 0 && v < 1"
"$HS" --sizes bd --N 500 --phi 0.363 --method edmd --time 2 --until-pressure 30 --growth-rate 1e-2 --output hs.data > c.txt 2> c.err
check "jampack-hs compression exit" $? "v == 0"
check "compression stops at its pressure" "$(value_of compression_beta_p_over_rho c.txt)" "v >= 30"
"$BIN/jampack-jam" --input hs.data --minimizer fire --dphi-min 1e-4 --final-cycle false > j.txt 2> j.err
check "jampack-jam reads the hard-sphere file" $? "v == 0"
check "phi_J above the hard-sphere start" "$(value_of sample_0_phi_J j.txt)" "v > 0.55 && v < 0.70"
expect_fail "--method is 'md'|method" out.data "$HS" --method md --output out.data
expect_fail "phi" out.data "$HS" --phi 1.5 --output out.data
finish
