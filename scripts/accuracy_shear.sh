#!/usr/bin/env bash
# Error against run time for constant-volume AQS (docs/accuracy.md), 3D BD, N = 2000, phi = 0.66:
#  (a) max force against wall time of one relaxation after a strain step of 1e-4, per minimizer
#      and scalar (trace-relaxation, tolerance 1e-30 so that each runs to its floor);
#  (b) sigma_xz(gamma) on [0, 0.02] as dgamma and the force tolerance vary, against the
#      reference dgamma = 1e-5, max |f| < 1e-14 (FIRE).
#   scripts/accuracy_shear.sh   -> out/accuracy/{relaxed.data, trace_*.csv, shear_*.csv, *.txt}
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-build/bin}
o=out/accuracy
mkdir -p $o
[ -s $o/relaxed.data ] || "$bin/jampack-shear" --sizes bd --N 2000 --phi 0.66 --seed 1 --minimizer fire \
  --gamma-max 0 --output $o/relaxed.data > $o/relaxed.txt
# (a) residual against time
for m in fire fire2 cg; do
  for p in double long-double; do
    t=$o/trace_${m}_${p}
    [ -s $t.txt ] && continue
    "$bin/trace-relaxation" --input $o/relaxed.data --dgamma 1e-4 --minimizer $m --precision $p \
      --ftol 1e-30 --max-iterations 30000 --csv $t.csv > $t.txt || true
    echo "trace $m $p: $(grep -E '^(status|max_force|wall_s):' $t.txt | tr '\n' ' ')"
  done
done
# (b) the stress-strain curve
shear() {  # label dgamma ftol [minimizer]
  local s=$o/shear_$1
  [ -s $s.txt ] && return
  "$bin/jampack-shear" --input $o/relaxed.data --minimizer "${4:-fire}" --dgamma "$2" --ftol "$3" \
    --gamma-max 0.02 --csv $s.csv > $s.txt || true
  echo "shear $1: $(grep -E '^(steps|force_evals|wall_s|status):' $s.txt | tr '\n' ' ')"
}
shear ref 1e-5 1e-14
for d in 1e-3 3e-4 1e-4 3e-5; do
  for f in 1e-6 1e-9 1e-12 1e-14; do shear "d${d}_f${f}" "$d" "$f"; done
done
shear "d1e-4_f1e-14_cg" 1e-4 1e-14 cg
