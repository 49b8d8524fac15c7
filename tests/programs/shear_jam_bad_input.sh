# jampack-shear and jampack-jam: every bad option gives a non-zero exit, a message naming the
# value, and no output or CSV file, before any simulation runs.
. "$(dirname "$0")/lib.sh"
SH="$BIN/jampack-shear"
JAM="$BIN/jampack-jam"

expect_fail "--dgamma is -0.001" s.csv "$SH" --N 64 --dgamma -1e-3 --csv s.csv
expect_fail "--dgamma is 0" s.csv "$SH" --N 64 --dgamma 0 --csv s.csv
expect_fail "--gamma-max is -0.1" s.csv "$SH" --N 64 --gamma-max -0.1 --csv s.csv
expect_fail "--minimizer is 'bogus'" s.csv "$SH" --N 64 --minimizer bogus --csv s.csv
expect_fail "cannot open input file 'missing.data'" s.csv "$SH" --input missing.data --csv s.csv
expect_fail "--phi is 1.5" s.csv "$SH" --N 64 --phi 1.5 --csv s.csv
expect_fail "--cyclic-amplitude is 0" s.csv "$SH" --N 64 --cyclic-amplitude 0 --csv s.csv
expect_fail "--cycles is -1" s.csv "$SH" --N 64 --cyclic-amplitude 0.01 --cycles -1 --csv s.csv
expect_fail "--ftol is 0" s.csv "$SH" --N 64 --ftol 0 --csv s.csv
expect_fail "--criterion is 'loose'" s.csv "$SH" --N 64 --criterion loose --csv s.csv
expect_fail "unrecognised option '--bogus'|unrecognized option '--bogus'" s.csv "$SH" --bogus 1 --csv s.csv
expect_fail "--dgamma" s.csv "$SH" --N 64 --dgamma abc --csv s.csv
expect_fail "--pressure is -0.001" s.csv "$SH" --N 64 --ensemble pressure --pressure -1e-3 --csv s.csv
expect_fail "--pressure is 0" s.csv "$SH" --N 64 --ensemble pressure --pressure 0 --csv s.csv
expect_fail "--ensemble pressure needs --pressure" s.csv "$SH" --N 64 --ensemble pressure --csv s.csv
expect_fail "--ensemble is 'enthalpy'" s.csv "$SH" --N 64 --ensemble enthalpy --csv s.csv
expect_fail "--every is 0" t.xyz "$SH" --N 64 --trajectory t.xyz --every 0
expect_fail "--samples is 0" s.csv "$SH" --N 64 --samples 0 --csv s.csv
expect_fail "--threads is -1" s.csv "$SH" --N 64 --samples 2 --threads -1 --csv s.csv
expect_fail "--eval-threads is -1" s.csv "$SH" --N 64 --eval-threads -1 --csv s.csv
expect_fail "--inputs 'nowhere/\*.data' matches no file" s.csv "$SH" --inputs 'nowhere/*.data' --csv s.csv
expect_fail "--samples 2 needs random starts" s.csv "$SH" --input missing.data --samples 2 --csv s.csv
expect_fail "--inputs gives the samples itself" s.csv "$SH" --inputs '*.data' --samples 2 --csv s.csv
expect_fail "--rescale-phi 0.6 rescales a file's packing: give --input" s.csv "$SH" --N 64 --rescale-phi 0.6 --csv s.csv
"$SH" --N 16 --phi 0.5 --gamma-max 0 --output r.data > /dev/null
expect_fail "--rescale-phi is 1.5" s.csv "$SH" --input r.data --rescale-phi 1.5 --csv s.csv
expect_fail "--rescale-phi is 0" s.csv "$SH" --input r.data --rescale-phi 0 --csv s.csv
expect_fail "--steady-window is 0" s.csv "$SH" --N 64 --samples 2 --steady-window 0 --average-csv s.csv

expect_fail "--samples is 0" j.data "$JAM" --N 32 --samples 0 --output j.data
expect_fail "--eval-threads is -3" j.data "$JAM" --N 32 --eval-threads -3 --output j.data
expect_fail "--samples is -2" j.data "$JAM" --N 32 --samples -2 --output j.data
expect_fail "--dphi-min is 0" j.data "$JAM" --N 32 --dphi-min 0 --output j.data
expect_fail "--final-decompress-fraction is 1" j.data "$JAM" --N 32 --final-decompress-fraction 1 --output j.data
expect_fail "--final-compress-step is 0" j.data "$JAM" --N 32 --final-compress-step 0 --output j.data
expect_fail "--phi is 1.5" j.data "$JAM" --N 32 --phi 1.5 --output j.data
expect_fail "--minimizer is 'bogus'" j.data "$JAM" --N 32 --minimizer bogus --output j.data
expect_fail "cannot open input file 'missing.data'" j.data "$JAM" --input missing.data --output j.data
expect_fail "--prepare is 'lattice'" j.data "$JAM" --N 32 --prepare lattice --output j.data
expect_fail "--eos-to is 1.5" eos.csv "$JAM" --N 32 --eos-to 1.5 --csv eos.csv
expect_fail "--from-phi-j is set without --input" eos.csv "$JAM" --N 32 --from-phi-j --eos-to 0.7 --csv eos.csv
expect_fail "--every is -3" t.xyz "$JAM" --N 32 --trajectory t.xyz --every -3
finish
