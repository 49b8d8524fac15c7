# Determinism of every program: the same command gives the same bits twice (summary lines,
# CSV and written packings; wall and CPU times aside), and jampack-jam and jampack-shear's
# samples give the same bits at --threads 1 and 2 (its samples are independent: sample k is
# computed from seed + k alone, whichever thread runs it); a shear run of one system of 2,500
# particles gives the same bits at --eval-threads 1 and 2 (threads inside each evaluation).
. "$(dirname "$0")/lib.sh"

# run <tag> <program> <args...>: runs in folder <tag>, stdout to <tag>/summary.txt
run() {
  local tag=$1
  shift
  mkdir -p "$tag"
  (cd "$tag" && "$@" > summary.txt 2> err.txt) || { echo "FAIL: $tag exit $?"; failures=$((failures + 1)); }
}

for k in 1 2; do
  run gen$k "$BIN/jampack-generate" --N 200 --sizes pd --phi 0.5 --seed 9 --output g.data
  run measure$k "$BIN/jampack-measure" --input ../gen1/g.data
  run shear$k "$BIN/jampack-shear" --N 64 --phi 0.7 --seed 4 --dgamma 1e-3 --gamma-max 0.01 --csv s.csv --output s.data
  run pshear$k "$BIN/jampack-shear" --N 64 --phi 0.7 --seed 4 --ensemble pressure --pressure 1e-3 --dgamma 1e-3 --gamma-max 0.01 \
    --csv s.csv --output s.data
  run cyclic$k "$BIN/jampack-shear" --N 64 --phi 0.7 --seed 4 --dgamma 1e-3 --cyclic-amplitude 3e-3 --cycles 2 --csv s.csv
  run hs$k "$BIN/jampack-hs" --sizes bd --N 100 --phi 0.3 --method swap --sweeps 50 --seed 6 --output h.data
done
for t in 1 2; do
  run shears_t$t "$BIN/jampack-shear" --N 64 --phi 0.62 --samples 3 --threads $t --ensemble pressure --pressure 1e-3 --dgamma 1e-3 \
    --gamma-max 0.01 --csv s.csv --average-csv a.csv
  grep -v -e wall_s -e '^threads:' shears_t$t/summary.txt > shears_t$t/summary_no_time.txt
done
for t in 1 2; do
  run evalt$t "$BIN/jampack-shear" --N 2500 --phi 0.7 --seed 4 --dgamma 1e-3 --gamma-max 0.005 --eval-threads $t --csv s.csv --output s.data
done
for t in 1 2; do
  for k in 1 2; do
    run jam_t${t}_$k "$BIN/jampack-jam" --N 32 --dim 2 --phi 0.8 --samples 2 --threads $t --dphi-min 1e-5 --eos-to 0.86 --eos-step 0.03 \
      --csv e.csv --output j.data
  done
done

same_bits "jampack-generate twice: the file" gen1/g.data gen2/g.data
same_bits "jampack-measure twice: the summary" measure1/summary.txt measure2/summary.txt
for p in shear pshear; do
  same_bits "jampack-shear ($p) twice: summary" ${p}1/summary.txt ${p}2/summary.txt
  same_bits "jampack-shear ($p) twice: CSV" ${p}1/s.csv ${p}2/s.csv
  same_bits "jampack-shear ($p) twice: packing" ${p}1/s.data ${p}2/s.data
done
same_bits "jampack-shear (cyclic) twice: summary" cyclic1/summary.txt cyclic2/summary.txt
same_bits "jampack-shear (cyclic) twice: CSV" cyclic1/s.csv cyclic2/s.csv
same_bits "jampack-hs twice: summary" hs1/summary.txt hs2/summary.txt
same_bits "jampack-hs twice: packing" hs1/h.data hs2/h.data
same_bits "jampack-shear --eval-threads 1 and 2: summary" evalt1/summary.txt evalt2/summary.txt
same_bits "jampack-shear --eval-threads 1 and 2: CSV" evalt1/s.csv evalt2/s.csv
same_bits "jampack-shear --eval-threads 1 and 2: packing" evalt1/s.data evalt2/s.data
same_bits "jampack-shear --samples 3 at --threads 1 and 2: summary" shears_t1/summary_no_time.txt shears_t2/summary_no_time.txt
same_bits "jampack-shear --samples 3 at --threads 1 and 2: averaged CSV" shears_t1/a.csv shears_t2/a.csv
for s in 0 1 2; do same_bits "jampack-shear --samples 3 at --threads 1 and 2: CSV of sample $s" shears_t1/s_$s.csv shears_t2/s_$s.csv; done
for other in jam_t1_2 jam_t2_1 jam_t2_2; do
  same_bits "jampack-jam $other against jam_t1_1: summary" jam_t1_1/summary.txt $other/summary.txt
  same_bits "jampack-jam $other against jam_t1_1: EOS CSV" jam_t1_1/e.csv $other/e.csv
  for s in 0 1; do same_bits "jampack-jam $other against jam_t1_1: packing of sample $s" jam_t1_1/j_$s.data $other/j_$s.data; done
done
finish
