#!/usr/bin/env bash
# How deep a swap-MC compression ladder equilibrates PD hard spheres (docs/hard_spheres.md,
# "Why the ladder"): from an equilibrated fluid at 0.58 (N = 1000, seed 1), K swap sweeps at each
# rung, then LS (g = 1e-3) to the next; at every rung the MC pressure (contact value) against
# BMCSL, and a proxy of the jamming density it leads to: LS at g = 1e-2 from a copy of the rung
# until beta P / rho = 1000 (not the SI's search, which sits lower). One line per rung.
#   scripts/swap_ladder_probe.sh OUTDIR K [PHIS]     e.g. OUTDIR 5000 "0.59 0.60 0.61 0.62 0.63 0.64 0.645 0.65 0.655"
# START=FILE begins from that state instead (its own phi is the first rung).
set -euo pipefail
cd "$(dirname "$0")/.."
hs=${BIN:-build/bin}/jampack-hs
out=$1; k=$2; phis=${3:-0.59 0.60 0.61 0.62 0.63 0.64 0.645 0.65 0.655}
mkdir -p "$out"
cur=${START:-$out/start.data}
[ -s "$cur" ] || "$hs" --sizes pd --N 1000 --phi 0.58 --seed 1 --method swap --sweeps 2000 --output "$cur" > "$out/start.txt" 2>&1
get() { grep -E "^$1:" "$2" | head -1 | cut -d' ' -f2; }
echo "rung_phi,beta_p_over_rho,error,bmcsl,swap_acceptance,grown_to,proxy_phi_at_1000"
for phi in $phis; do
  "$hs" --input "$cur" --seed 1 --method swap --sweeps "$k" --grow-to "$phi" --output "$out/at$phi.data" > "$out/at$phi.txt" 2>&1
  "$hs" --input "$out/at$phi.data" --seed 1 --method edmd --time 1 --until-pressure 1000 --growth-rate 1e-2 > "$out/proxy$phi.txt" 2>&1
  f=$out/at$phi.txt
  echo "$(get sampled_phi "$f"),$(get beta_p_over_rho "$f"),$(get beta_p_over_rho_error "$f"),$(get bmcsl "$f"),$(get swap_acceptance "$f"),$phi,$(get phi "$out/proxy$phi.txt")"
  cur=$out/at$phi.data
done
