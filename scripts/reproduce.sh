#!/usr/bin/env bash
# One command per result of the paper (docs/reproduction.md):
#   scripts/reproduce.sh TARGET [--scale smoke|quick|paper] [--jobs J]
# Targets:
#   table-s1  constant-pressure steady states over samples and pressures, the fits of Table S1
#             (P_0, phi_c^P, sigma_0, phi_c^sigma, mu_0, beta) with a declared fit range and
#             bootstrap errors, and SI Fig. S4 / main Fig. 2 from the same runs (fig2 and s4 are
#             aliases)
#   fig3a     constant-volume steady states at fixed phi against the constant-pressure EOS of
#             table-s1 (one EOS for both protocols; runs table-s1 first)
#   s2        mechanical annealing at phi_a = 0.650, 0.653, 0.656 (gamma_max 0.07, dgamma 1e-3,
#             up to 2000 cycles) and phi_j of every annealed packing (SI Fig. S2)
#   fig1      shear jamming of the s2 packings at constant volume, dgamma 1e-4 (runs s2 first)
#   phi-j     jamming densities: random starts (BD, PD), the BD thermal start (Methods i, LS rate
#             3e-2 to beta P / rho = 1000) and the PD swap starts over phi_g (Methods ii)
#   fig4      the PD jamming phase diagram (main Fig. 4; SI Figs. S1, S6, S8, S11 from the same runs,
#             s6 s8 s11 aliases): PD packings jammed at phi_j ~ 0.689 (swap at phi_g = 0.65, Methods
#             ii), their isotropic EOS P_iso from phi_j, and constant-volume AQS of each packing
#             rescaled to packing fractions below phi_j (shear jamming) and above it
#   fig2-pd   dilatancy of PD packings under constant-pressure AQS (main Fig. 2c-d; the PD points of
#             Fig. 3c-d, the amount of dilation and Table S1's PD row from constant pressure): PD
#             packings jammed at phi_j ~ 0.660 and 0.689 (swap at phi_g = 0.57 and 0.65, Methods ii),
#             each sheared at constant pressure P from its own phi_j
#   all       all of the above
# Scales: smoke (N = 64, 2 samples: checks the pipeline in seconds, no physics), quick (N = 500,
# 8 samples, P >= 1e-4, gamma to 1.5 at dgamma 1e-3: table-s1 3,200 CPU-s, about 30 min of 2
# cores, and fig3a 1,770 CPU-s more; s2 and fig1 a day; fig4 at N = 1000 PD, 4 packings of
# 500-540 CPU-s each on an idle core (1,400 beside other runs), their isotropic EOS (--from-phi-j)
# 15 s each and 28 shear runs of 42-146 s (110-600 beside other runs): about 40 minutes of 2 idle cores; fig2-pd at N = 1000 PD, 4 packings at each of 2 phi_g, 300-1,250
# CPU-s each, and 40 constant-pressure runs to gamma 3, 140-1,700 CPU-s each: about 4.5 hours of 2 cores), paper (N = 2000, 20 samples, P down to 1e-5,
# dgamma 1e-4: a cluster). Every run
# writes its own summary and CSV under out/reproduce/<scale>/<target>/ (REPRODUCE_OUT replaces
# out/reproduce) when it ends and is
# skipped when its summary exists, so a target resumes where it stopped. MPIRUN (e.g.
# "mpirun -np 16", a build with JAMPACK_MPI) spreads jampack-jam's samples over ranks. Figures (PNG) and
# tables (CSV, markdown on stdout) are made at the end from whatever runs are there.
# The BD phase diagram (S10), the isotropic EOS (P_0') and the gamma_max scan (S12) have no
# target yet.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/summary.sh
target=${1:?usage: scripts/reproduce.sh table-s1|fig2|s4|fig3a|s2|fig1|phi-j|fig4|fig2-pd|all [--scale smoke|quick|paper] [--jobs J]}
shift
scale=quick
jobs=2
while [ $# -gt 0 ]; do
  case $1 in
    --scale) scale=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    *) echo "reproduce.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
case $scale in
  smoke) n=64; samples=2; pressures="1e-3 1e-2 1e-1"; phis_cv="0.66 0.70"; gmax=0.3; dg_cp=1e-3; cycles=5; gmax_cv=0.05
         jam_n=250; jam_samples=1; swap_n=250; swap_samples=1; phis_g="0.50"; fig2_phis_g=""
         f4_n=128; f4_samples=2; f4_prep=(PREPARE=random SIZES=pd); f4_phis="0.62 0.64 0.68 0.70"; f4_dg=1e-3; f4_gmax=0.05; f4_eos_to=0.70; f4_eos_step=2e-3
         f2_n=400; f2_samples=2; f2_prep=(PREPARE=swap RUNG_CYCLES=20 HYBRID_CYCLES=20 "JAM_OPTS=--final-decompress-fraction 0.5 --final-compress-step 1e-4"); f2_phis_g="0.55 0.57"; f2_pressures="1e-3 1e-2 1e-1"; f2_dg=1e-3; f2_gmax=0.05 ;;
  quick) n=500; samples=8; pressures="1e-4 3e-4 1e-3 3e-3 1e-2"; phis_cv="0.648 0.652 0.660 0.675"; gmax=1.5; dg_cp=1e-3; cycles=2000; gmax_cv=0.3
         jam_n=500; jam_samples=8; swap_n=500; swap_samples=4; phis_g="0.58 0.61 0.63 0.64 0.65"; fig2_phis_g=""
         f4_n=1000; f4_samples=4; f4_prep=(PREPARE=swap); f4_phis="0.670 0.680 0.685 0.690 0.695 0.705 0.715"; f4_dg=1e-3; f4_gmax=1.5; f4_eos_to=0.72; f4_eos_step=1e-4
         f2_n=1000; f2_samples=4; f2_prep=(PREPARE=swap); f2_phis_g="0.57 0.65"; f2_pressures="1e-4 3e-4 1e-3 3e-3 1e-2"; f2_dg=1e-3; f2_gmax=3 ;;
  paper) n=2000; samples=20; pressures="1e-5 3e-5 1e-4 3e-4 1e-3 3e-3 1e-2"; phis_cv="0.648 0.652 0.660 0.675"; gmax=2; dg_cp=1e-4; cycles=2000; gmax_cv=0.3
         jam_n=2000; jam_samples=8; swap_n=1000; swap_samples=4; phis_g="0.58 0.61 0.63 0.64 0.65"; fig2_phis_g="0.57 0.65"
         f4_n=2000; f4_samples=64; f4_prep=(PREPARE=swap); f4_phis="0.660 0.670 0.680 0.685 0.692 0.70 0.71 0.72"; f4_dg=1e-4; f4_gmax=2; f4_eos_to=0.72; f4_eos_step=1e-4
         f2_n=2000; f2_samples=64; f2_prep=(PREPARE=swap); f2_phis_g="0.57 0.65"; f2_pressures="1e-5 3e-5 1e-4 3e-4 1e-3 3e-3 1e-2"; f2_dg=1e-4; f2_gmax=2 ;;
  *) echo "reproduce.sh: --scale is '$scale'; it must be smoke, quick or paper" >&2; exit 2 ;;
esac
case $jobs in '' | *[!0-9]* | 0) echo "reproduce.sh: --jobs is '$jobs'; it must be an integer >= 1" >&2; exit 2 ;; esac
bin=${BIN:-build/bin}
require_programs "$bin" jampack-jam jampack-shear
root=${REPRODUCE_OUT:-out/reproduce}/$scale
py=/usr/bin/python3

table_s1() {
  local dir=$root/table-s1
  N=$n SAMPLES=$samples SEED=1 JOBS=$jobs DGAMMA=$dg_cp GAMMA_MAX=$gmax BIN=$bin scripts/reproduce/shear_scan.sh "$dir" "$pressures"
  $py scripts/analyze_table_s1.py "$dir" "$dir/table_s1" | tee "$dir/table_s1.md"
}

fig3a() {
  table_s1
  local dir=$root/fig3a
  ENSEMBLE=volume N=$n SAMPLES=$samples SEED=1 JOBS=$jobs DGAMMA=$dg_cp GAMMA_MAX=$gmax BIN=$bin \
    scripts/reproduce/shear_scan.sh "$dir" "$phis_cv"
  $py scripts/analyze_fig3a.py "$dir" "$root/table-s1" "$dir/fig3a.png" | tee "$dir/fig3a.md"
}

# once <summary.txt> cmd...: runs cmd with stdout to the summary unless a finished one exists;
# the summary appears whole when cmd ends (an unfinished or interrupted one is rerun next time)
once() {
  summary_done "$1" && return 0
  summary_run "$@" || summary_not_run $? "reproduce.sh: $1"
}

s2() {
  local dir=$root/s2
  mkdir -p "$dir"
  for pa in 0.650 0.653 0.656; do
    once "$dir/anneal_$pa.txt" ${MPIRUN:-} "$bin/jampack-jam" --dim 3 --sizes bd --N "$n" --samples "$samples" --seed 1 \
      --threads "$jobs" --quiet --anneal-phi "$pa" --anneal-amplitude 0.07 --anneal-dgamma 1e-3 --anneal-cycles "$cycles" \
      --output "$dir/anneal_$pa.data" --output-annealed "$dir/annealed_$pa.data"
  done
  $py scripts/analyze_annealing.py "$dir" | tee "$dir/s2.md"
}

fig1() {
  s2
  local dir=$root/fig1
  mkdir -p "$dir"
  for pa in 0.650 0.653 0.656; do
    ls "$root"/s2/annealed_${pa}*.data > /dev/null 2>&1 || { echo "fig1: no annealed packings at $pa" >&2; continue; }
    once "$dir/shear_$pa.txt" "$bin/jampack-shear" --inputs "$root/s2/annealed_${pa}*.data" --dgamma 1e-4 --gamma-max "$gmax_cv" \
      --threads "$jobs" --quiet --csv "$dir/shear_$pa.csv" --average-csv "$dir/shear_$pa.mean.csv"
  done
  $py scripts/analyze_shear_jamming.py "$dir" "$dir/fig1.png" | tee "$dir/fig1.md"
}

phi_j() {
  local dir=$root/phi-j
  for sizes in bd pd; do  # the SI's random starts
    PREPARE=random SIZES=$sizes N=$jam_n SAMPLES=$jam_samples JOBS=$jobs BIN=$bin scripts/reproduce/jam_scan.sh "$dir"
  done
  PREPARE=thermal N=$jam_n SAMPLES=$jam_samples JOBS=$jobs BIN=$bin scripts/reproduce/jam_scan.sh "$dir" 3e-2  # Methods (i)
  PREPARE=swap N=$swap_n SAMPLES=$swap_samples JOBS=$jobs BIN=$bin scripts/reproduce/jam_scan.sh "$dir" "$phis_g"  # Methods (ii)
  # the two PD packings of Fig. 2c-d (phi_j 0.660 and 0.689) at the paper's N
  [ -z "$fig2_phis_g" ] || PREPARE=swap N=2000 SAMPLES=$swap_samples JOBS=$jobs BIN=$bin scripts/reproduce/jam_scan.sh "$dir" "$fig2_phis_g"
  $py scripts/analyze_jam_scan.py "$dir" "$dir/phi_j.csv" "$dir/phi_j.png" | tee "$dir/phi_j.md"
}

fig4() {
  local dir=$root/fig4 f k
  env "${f4_prep[@]}" N=$f4_n SAMPLES=$f4_samples JOBS=$jobs BIN=$bin scripts/reproduce/jam_scan.sh "$dir/prep" 0.65
  mkdir -p "$dir/eos"
  for f in "$dir"/prep/*_s*.data; do  # P_iso: isotropic compression of each packing from its phi_j
    k=${f##*_s}; k=${k%.data}
    once "$dir/eos/iso_s$k.txt" "$bin/jampack-jam" --input "$f" --from-phi-j --quiet --eos-to "$f4_eos_to" --eos-step "$f4_eos_step" --csv "$dir/eos/iso_s$k.csv"
  done
  JOBS=$jobs DGAMMA=$f4_dg GAMMA_MAX=$f4_gmax THRESHOLD=1e-8 BIN=$bin scripts/reproduce/rescale_scan.sh "$dir/scan" "$f4_phis" "$dir"/prep/*_s*.data
  $py scripts/analyze_fig4.py "$dir/scan" "$dir/prep" "$dir/eos" "$dir/fig4" | tee "$dir/fig4.md"
}

fig2_pd() {
  local dir=$root/fig2-pd g
  env "${f2_prep[@]}" N=$f2_n SAMPLES=$f2_samples JOBS=$jobs BIN=$bin scripts/reproduce/jam_scan.sh "$dir/prep" "$f2_phis_g"
  for g in $f2_phis_g; do
    ENSEMBLE=pressure JOBS=$jobs DGAMMA=$f2_dg GAMMA_MAX=$f2_gmax BIN=$bin \
      scripts/reproduce/rescale_scan.sh "$dir/scan_phig$g" "$f2_pressures" "$dir"/prep/*_phig${g}_s*.data
  done
  $py scripts/analyze_dilatancy.py "$dir" "$dir/fig2_pd" | tee "$dir/fig2_pd.md"
}

case $target in
  table-s1 | fig2 | s4) table_s1 ;;
  fig3a) fig3a ;;
  s2) s2 ;;
  fig1) fig1 ;;
  phi-j) phi_j ;;
  fig4 | s6 | s8 | s11) fig4 ;;
  fig2-pd) fig2_pd ;;
  all) fig3a; fig1; phi_j; fig4; fig2_pd ;;
  *) echo "reproduce.sh: target '$target' is not one of table-s1, fig2, s4, fig3a, s2, fig1, phi-j, fig4, s6, s8, s11, fig2-pd, all (see docs/reproduction.md for the open ones)" >&2; exit 2 ;;
esac
