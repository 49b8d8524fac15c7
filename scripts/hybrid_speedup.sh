#!/usr/bin/env bash
# Equilibration speed-up of the EDMD/swap-MC hybrid (issue 10 item 3): the time for the
# self-intermediate scattering function F_s(k, t) at the first peak of S(k) to fall to 1/e
# (tau_alpha), for plain EDMD, plain swap MC and the hybrid, from the same equilibrated PD state
# at each phi; in each method's own unit and in CPU seconds.
#
#   scripts/hybrid_speedup.sh BIN_DIR [N (500)] [phis ("0.58 0.62 0.64")] [out dir (hybrid-speedup-out)]
#
# Per phi: random PD start at 0.55 (LS), 100 hybrid cycles, LS growth (rate 1e-3) to phi,
# 200 hybrid cycles at phi (the measured start, phi_<phi>.data); then jampack-hs --relaxation
# with each method from that file, all at the k of the first peak of S(k) that the EDMD run
# finds on it (the peak of a small box is noisy, so the methods share one k). EDMD samples every 0.5 time units (Andersen rate 0.1), swap
# MC every 20 sweeps (p_swap 0.2), the hybrid every 5 cycles of 0.1 EDMD time + 1 swap sweep.
# Writes out/relaxation.csv (one row per phi and method) and out/fs_<method>_<phi>.csv (F_s(t)).
set -euo pipefail
bin=${1:?usage: hybrid_speedup.sh BIN_DIR [N] [phis] [out]}
n=${2:-500}
phis=${3:-0.58 0.62 0.64}
out=${4:-hybrid-speedup-out}
hs="$bin/jampack-hs"
mkdir -p "$out"
csv="$out/relaxation.csv"
echo "phi,N,method,unit,k,tau_alpha,tau_alpha_cpu_seconds,samples,fs_last,status" > "$csv"
value() { grep "^$1:" | head -1 | sed "s/^$1: //"; }
for phi in $phis; do
  start="$out/phi_$phi.data"
  "$hs" --sizes pd --N "$n" --phi 0.55 --seed 1 --method hybrid --sweeps 100 --grow-to "$phi" --growth-rate 1e-3 --output "$out/grown_$phi.data" > /dev/null
  "$hs" --input "$out/grown_$phi.data" --seed 2 --method hybrid --sweeps 200 --output "$start" > /dev/null
  k=0
  for method in edmd swap hybrid; do
    case $method in
      edmd) args=(--sample-every 0.5 --max-samples 2000) ;;
      swap) args=(--sample-every 20 --max-samples 2000) ;;
      hybrid) args=(--sample-every 5 --md-time 0.1 --max-samples 2000) ;;
    esac
    res=$("$hs" --input "$start" --seed 3 --method "$method" --relaxation --k "$k" "${args[@]}" --fs-output "$out/fs_${method}_$phi.csv" 2>/dev/null || true)
    [ "$method" = edmd ] && k=$(value k <<< "$res")
    echo "$phi,$n,$method,$(value unit <<< "$res"),$(value k <<< "$res"),$(value tau_alpha <<< "$res"),$(value tau_alpha_cpu_seconds <<< "$res"),$(value samples <<< "$res"),$(value fs_last <<< "$res"),$(value status <<< "$res")" | tee -a "$csv"
  done
done
echo "CSV: $csv"
