# jampack-shear over several samples: the averaged curve is the step-by-step mean of the
# samples' own CSVs (an awk oracle over the per-sample files), the sample lines are those of the
# single runs with the same seeds (sample k = seed + k), and --inputs takes its samples from
# files, sorted, giving the same per-sample results as the runs that wrote those files; and
# --trajectory writes its frames.
. "$(dirname "$0")/lib.sh"
SH="$BIN/jampack-shear"
common=(--N 64 --phi 0.62 --ensemble pressure --pressure 1e-3 --dgamma 1e-3 --gamma-max 0.02)

"$SH" "${common[@]}" --samples 3 --seed 5 --csv s.csv --average-csv a.csv --output p.data > m.txt
check "jampack-shear --samples 3 exit" $? "v == 0"
check "average_samples" "$(value_of average_samples m.txt)" "v == 3"
check "average_steps" "$(value_of average_steps m.txt)" "v == 20"
# oracle: phi at step i averaged over s_0..s_2 (step 0, the relaxed start, is not in the average)
col=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "phi") print i}' s_0.csv)
worst=$(awk -F, -v c="$col" 'FNR == 1 {f++; next} f <= 3 && $1 > 0 {sum[$1] += $c; n[$1]++}
  f == 4 {i = FNR - 1; m = sum[i] / n[i]; d = m - $3; if (d < 0) d = -d; if (d > w) w = d} END {print w + 0}' s_0.csv s_1.csv s_2.csv a.csv)
check "max |<phi> from a.csv - mean of the samples' phi|" "$worst" "v < 1e-15"
rows=$(($(wc -l < a.csv) - 1))
check "averaged CSV rows" "$rows" "v == 20"

"$SH" "${common[@]}" --seed 6 --csv one.csv > one.txt
same_bits "sample 1 of --seed 5 --samples 3 is the single run of seed 6: CSV" one.csv s_1.csv
check "its final phi" "$(value_of sample_1_phi m.txt)" "v == $(value_of phi one.txt)"

mkdir -p in && cp p_0.data in/a.data && cp p_2.data in/b.data
"$SH" --inputs 'in/*.data' --ensemble pressure --pressure 1e-3 --dgamma 1e-3 --gamma-max 0.005 > f.txt
check "--inputs exit" $? "v == 0"
check "--inputs samples" "$(value_of samples f.txt)" "v == 2"
"$SH" --input in/b.data --ensemble pressure --pressure 1e-3 --dgamma 1e-3 --gamma-max 0.005 > b.txt
check "--inputs sample 1 (in/b.data) final phi" "$(value_of sample_1_phi f.txt)" "v == $(value_of phi b.txt)"

# --trajectory: one frame for the relaxed start and one every --every steps, the particle count
# on each frame's first line, and the final frame's strain that of the run's end
"$SH" --N 64 --phi 0.7 --dgamma 1e-3 --gamma-max 0.01 --trajectory t.xyz --every 5 > t.txt
check "--trajectory exit" $? "v == 0"
check "frames (steps 0, 5, 10)" "$(grep -c 'step=' t.xyz)" "v == 3"
check "lines" "$(wc -l < t.xyz)" "v == 3 * 66"
check "last frame's strain" "$(grep -o 'strain=[^ ]*' t.xyz | tail -n 1 | cut -d= -f2)" "v > 0.00999999 && v < 0.01000001"
# jampack-jam --trajectory: frames of the search, the last one at the packing written by --output
"$BIN/jampack-jam" --N 32 --dim 2 --phi 0.8 --dphi-min 1e-4 --trajectory j.xyz --every 20 --output j.xyz.data --quiet > j.txt
check "jampack-jam --trajectory exit" $? "v == 0"
check "jampack-jam frames" "$(grep -c 'step=' j.xyz)" "v >= 2"
check "jampack-jam frame size" "$(head -n 1 j.xyz)" "v == 32"
finish
