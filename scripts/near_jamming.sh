#!/usr/bin/env bash
# Near jamming in each scalar (docs/stability.md, issue 14 item 4): one BD packing at its
# jamming density phi_J (jampack-jam, harmonic, double), then enthalpy minimizations at
# P = 1e-4, 1e-5, ..., down to P_MIN, each started from the one above it (a slow decompression
# towards phi_J), with force tolerance P * FTOL_FACTOR (default 1e-6: at 1e-3 the weakest contact
# of a harmonic packing below P = 1e-7 is not resolved, and N_c falls one short of isostatic).
# Per pressure and scalar: status, phi, the contact count N_c of the non-rattlers against the
# isostatic count d (N - N_r) - d + 1, and the cost. A tolerance below the scalar's round-off
# floor is refused by the program before any work: that is where the scalar stops.
#
#   scripts/near_jamming.sh [build dir] [output dir]
#   N=128 SEED=1 DIM=3 P_MIN=1e-12 FTOL_FACTOR=1e-6 POTENTIALS="harmonic hertzian" PRECISIONS="double long-double quad"
#
# Prints one row per pressure: potential precision P status phi max_force N_c isostatic N_r
# force_evals wall_s; then scripts/analyze_near_jamming.py reads them (rows.txt) for the
# exponent of P against phi - phi_J from successive decades.
set -uo pipefail
BIN=${1:-build}/bin
OUT=${2:-out/near_jamming}
N=${N:-128}
SEED=${SEED:-1}
DIM=${DIM:-3}
P_MIN=${P_MIN:-1e-12}
FTOL_FACTOR=${FTOL_FACTOR:-1e-6}
POTENTIALS=${POTENTIALS:-harmonic hertzian}
PRECISIONS=${PRECISIONS:-double long-double quad}
mkdir -p "$OUT"
start="$OUT/start_N${N}_s${SEED}.data"
[ "$DIM" = 3 ] || start="$OUT/start_${DIM}d_N${N}_s${SEED}.data"
if [ ! -f "$start" ]; then
  "$BIN/jampack-jam" --dim "$DIM" --N "$N" --seed "$SEED" --quiet --output "$start" > "$OUT/start.txt" || { cat "$OUT/start.txt"; exit 1; }
fi
phij=$(sed -n 's/^phi_J_mean: //p' "$OUT/start.txt")
rows="$OUT/rows.txt"
echo "# ${DIM}D N $N seed $SEED phi_J $phij (harmonic search, double); ftol = $FTOL_FACTOR P; $(date -u +%F) $(lscpu | sed -n 's/^Model name: *//p' | head -1)" > "$rows"
echo "potential precision P status phi max_force N_c isostatic N_r force_evals wall_s" >> "$rows"
value() { sed -n "s/^$1: //p" "$2" | head -n 1; }
pressures() {
  python3 -c "import math; lo = round(-math.log10(float('$P_MIN'))); print(' '.join('1e-%d' % k for k in range(4, lo + 1)))"
}
for pot in $POTENTIALS; do
  for prec in $PRECISIONS; do
    prev="$start"
    for P in $(pressures); do
      tag="${pot}_${prec}_P$P"
      ftol=$(python3 -c "print('%.3g' % (float('$P') * float('$FTOL_FACTOR')))")
      "$BIN/jampack-shear" --input "$prev" --potential "$pot" --precision "$prec" --ensemble pressure --pressure "$P" \
        --ptol 1e-6 --gamma-max 0 --ftol "$ftol" --quiet --output "$OUT/$tag.data" > "$OUT/$tag.txt" 2>&1
      rc=$?
      if [ ! -f "$OUT/$tag.data" ]; then  # refused (a tolerance below the floor) or failed: the scalar stops here
        why=$(head -c 300 "$OUT/$tag.txt" | tr '\n' ' ')
        echo "$pot $prec $P refused - - - - - - - # $why" >> "$rows"
        break
      fi
      "$BIN/jampack-measure" --input "$OUT/$tag.data" --potential "$pot" --precision "$prec" > "$OUT/$tag.measure.txt"
      nr=$(value rattlers "$OUT/$tag.measure.txt")
      znr=$(value Z_NR "$OUT/$tag.measure.txt")
      read -r nc iso < <(python3 -c "n = $N - $nr; print(round($znr * n / 2), $DIM * n - $DIM + 1)")
      echo "$pot $prec $P $(value status "$OUT/$tag.txt") $(value phi "$OUT/$tag.txt") $(value max_force "$OUT/$tag.txt") $nc $iso $nr $(value force_evals "$OUT/$tag.txt") $(value wall_s "$OUT/$tag.txt")" >> "$rows"
      tail -n 1 "$rows"
      [ $rc -eq 0 ] || break
      prev="$OUT/$tag.data"
    done
  done
done
python3 "$(dirname "$0")/analyze_near_jamming.py" "$rows" | tee "$OUT/table.md"
