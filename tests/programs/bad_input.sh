# Every bad input gives a non-zero exit, a message naming the value, and no output file.
. "$(dirname "$0")/lib.sh"
G="$BIN/jampack-generate"
M="$BIN/jampack-measure"

expect_fail "unrecognised option '--bogus'|unrecognized option '--bogus'" out.data "$G" --bogus 1 --output out.data
expect_fail "--N is 1" out.data "$G" --N 1 --output out.data
expect_fail "--phi is 1.5" out.data "$G" --phi 1.5 --output out.data
expect_fail "--N is 2000000000: that needs about 2000 GB" out.data "$G" --N 2000000000 --output out.data
expect_fail "--N is 2000000000: that needs about 2000 GB" - "$BIN/jampack-shear" --N 2000000000
expect_fail "--dgamma 1e-10 takes 3000000000 steps" - "$BIN/jampack-shear" --N 100 --dgamma 1e-10
expect_fail "--ftol 1e-16 is below the round-off floor 1.77636e-15 of this packing in double .*--precision long-double" out.data "$BIN/jampack-shear" --N 100 --ftol 1e-16 --output out.data
expect_fail "--phi is 0" out.data "$G" --phi 0 --output out.data
expect_fail "--phi is -0.2" out.data "$G" --phi -0.2 --output out.data
expect_fail "--dim is 4" out.data "$G" --dim 4 --output out.data
expect_fail "--sizes is 'tri'" out.data "$G" --sizes tri --output out.data
expect_fail "output" - "$G" --N 10
expect_fail "cannot open .*nonexistent/x.data" - "$G" --N 10 --output nonexistent/x.data
# Boost.Program_options loops forever on its own placeholders in an argument (fuzz/fuzz_options.cpp)
expect_fail "argument 1 \('--%canonical_option%'\) holds '%canonical_option%'" out.data timeout 20 "$G" --%canonical_option% --output out.data
expect_fail "holds '%canonical_option%'" - timeout 20 "$BIN/jampack-hs" -%canonical_option%-grow-to
# jampack-hs checks every option before it makes its start (10^6 spheres would take minutes)
expect_fail "--method is 'foo'; choose mc, swap, edmd or hybrid" out.data timeout 20 "$BIN/jampack-hs" --N 1000000 --method foo --output out.data
expect_fail "--p-swap is 2" - timeout 20 "$BIN/jampack-hs" --N 1000000 --method swap --sweeps 10 --p-swap 2
expect_fail "--method swap needs --sweeps S > 0" - timeout 20 "$BIN/jampack-hs" --N 1000000 --method swap

"$G" --N 100 --phi 0.6 --output good.data > /dev/null
expect_fail "cannot open input file 'missing.data'" - "$M" --input missing.data
expect_fail "--precision is 'single'" - "$M" --input good.data --precision single
expect_fail "--potential is 'lj'" - "$M" --input good.data --potential lj

head -n 40 good.data > truncated.data
expect_fail "truncated" - "$M" --input truncated.data
sed '0,/^1 [12] /s/^1 \([12]\) [0-9.e+-]* /1 \1 -1 /' good.data > negdiam.data
expect_fail "diameter of atom 1 is -1" - "$M" --input negdiam.data
sed '0,/^2 [12] /s/^2 \([12]\) \([0-9.e+-]*\) \([0-9.e+-]*\) [0-9.e+-]* /2 \1 \2 \3 nan /' good.data > nan.data
expect_fail "coordinate is nan" - "$M" --input nan.data
sed 's/^3 \([12]\) [^ ]* /3 \1 oops /' good.data > malformed.data
expect_fail "diameter 'oops' is not a number" - "$M" --input malformed.data
printf 'not a data file\n\nhello world\n' > garbage.data
expect_fail "no 'atoms' count" - "$M" --input garbage.data

# a box too small for the interaction range: 4 particles at phi 0.5
"$G" --N 4 --phi 0.5 --output tiny.data > /dev/null
expect_fail "box width .* is not larger than 2 x \\(interaction range \\+ skin\\) = " - "$M" --input tiny.data
# two particles at one point: the force between them has no direction (it would be NaN)
awk '/^2 [12] / && !done { $5 = x5; $6 = x6; $7 = x7; done = 1 } /^1 [12] / && !one { x5 = $5; x6 = $6; x7 = $7; one = 1 } { print }' good.data > coincident.data
expect_fail "particles [0-9]+ and [0-9]+ coincide \\(separation 0\\)" - "$M" --input coincident.data
expect_fail "particles [0-9]+ and [0-9]+ coincide" out.data "$BIN/jampack-shear" --input coincident.data --gamma-max 0 --output out.data
finish
