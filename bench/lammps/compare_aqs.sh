#!/usr/bin/env bash
# AQS strain steps, jampack against Debian's LAMMPS on the same packing and tolerance, in one run
# (docs/performance.md).
#
#   bench/lammps/compare_aqs.sh [build-dir] [N] [steps] [P]
#
# One relaxed 3D BD harmonic packing at phi = 0.66 (bench-write-packing), then `steps` strain
# steps of dgamma = 1e-4, each relaxed until the max force component is below 1e-14:
#   - constant volume (`min_modify norm max`; change_box ... remap for the affine step): LAMMPS
#     CG with its default line search (quadratic) and with `min_modify line forcezero`, LAMMPS
#     FIRE at its default timestep 0.005 and at jampack's 0.05 (tmax 10, so dt_max = 0.5 as in
#     jampack; LAMMPS' `fire` is the 2020 FIRE of Guenole et al., jampack's `fire2`); jampack CG,
#     FIRE and FIRE 2.0;
#   - constant pressure P (default 1e-3): LAMMPS CG with `fix box/relax iso P`, jampack CG and
#     FIRE minimizing the enthalpy (and |P - P*|/P* < 1e-4).
# LAMMPS' harmonic pair is tabulated (pair_style table spline; energies match to ~1e-14).
# Prints per-step CPU seconds, force evaluations and the residual reached; LAMMPS' stop reasons.
# Skips (exit 0) with the apt-get command where lmp is not installed (REQUIRE_LAMMPS=1: exit 1).
set -euo pipefail
. "$(dirname "$0")/common.sh"
build=${1:-build}
n=${2:-2000}
steps=${3:-20}
P=${4:-1e-3}
lmp=${LMP:-lmp}
require_lammps bench/lammps/compare_aqs.sh
for prog in bench-write-packing jampack-shear; do
  [ -x "$build/bin/$prog" ] || { echo "compare_aqs.sh: $build/bin/$prog missing (cmake --build $build --target benchmarks jampack-shear)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/bench-write-packing" relaxed "$n" "$work/packing.data" > /dev/null
gmax=$(python3 -c "print($steps * 1e-4)")
lz=$(box_length "$work/packing.data" zlo)
dxz=$(python3 -c "print(repr(1e-4 * $lz))")

write_harmonic_table "$work/harmonic.table"

lammps_run() {  # name min_style extra-fix
  cat > "$work/in.$1" <<IN
$(lammps_head "$work/packing.data" "$work/harmonic.table")
thermo_style custom step pe press pxz fmax
thermo_modify format float %.17g
min_style $2
min_modify norm max
$3
minimize 0 1e-14 1000000 10000000
variable i loop $steps
label loop
change_box all xz delta $dxz remap units box
minimize 0 1e-14 1000000 10000000
next i
jump SELF loop
IN
  (cd "$work" && "$lmp" -in "in.$1" -log "log.$1" -screen none) || { tail -20 "$work/log.$1" >&2; return 1; }
  python3 - "$work/log.$1" "$1" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
loops = [(float(t), ) for t in re.findall(r"Loop time of (\S+) on", text)]
cpu = [float(c) for c in re.findall(r"(\S+)% CPU use", text)]
evals = [int(b) for a, b in re.findall(r"Iterations, force evaluations = (\d+) (\d+)", text)]
fmax = [float(f) for f in re.findall(r"Force max component initial, final = \S+ (\S+)", text)]
stops = re.findall(r"Stopping criterion = (.*)", text)
# first minimization relaxes the start; the rest are strain steps
t = [l[0] * (c / 100 if c else 1) for l, c in zip(loops, cpu + [100] * len(loops))][1:]
e = evals[1:]
n = len(e)
print(f"{sys.argv[2]:<22} steps {n:3d}  cpu_s/step {sum(t)/n:.4f}  evals/step {sum(e)/n:8.0f}  us/eval {1e6*sum(t)/sum(e):7.1f}  "
      f"max_force(worst) {max(fmax[1:]):.2e}  stops: {sorted(set(stops[1:]))}")
PY
}

jampack_run() {  # name minimizer [extra options]
  local name=$1 m=$2
  shift 2
  "$build/bin/jampack-shear" --input "$work/packing.data" --minimizer "$m" --ftol 1e-14 --dgamma 1e-4 \
    --gamma-max "$gmax" --csv "$work/$name.csv" "$@" > "$work/$name.txt" 2> /dev/null || true
  python3 - "$work/$name.csv" "$name" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
steps = rows[1:]
cpu = [float(r["cpu_s"]) for r in rows]
t = cpu[-1] - cpu[0]
e = sum(int(r["force_evals"]) for r in steps)
n = len(steps)
fails = sum(r["status"] != "converged" for r in steps)
perr = max(float(r["pressure_error"]) for r in steps)
print(f"{sys.argv[2]:<22} steps {n:3d}  cpu_s/step {t/n:.4f}  evals/step {e/n:8.0f}  us/eval {1e6*t/e:7.1f}  "
      f"max_force(worst) {max(float(r['max_force']) for r in steps):.2e}  not_converged {fails}  pressure_error(worst) {perr:.1e}")
PY
}

echo "LAMMPS: $("$lmp" -h 2>/dev/null | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -1)"
echo "N $n, phi 0.66, dgamma 1e-4, $steps steps, max force component < 1e-14"
echo "-- constant volume"
lammps_run lammps-cg cg ""
lammps_run lammps-cg-forcezero cg "min_modify line forcezero"
lammps_run lammps-fire-dt0.005 fire ""
lammps_run lammps-fire-dt0.05 fire "timestep 0.05
min_modify tmax 10"
jampack_run jampack-cg cg
jampack_run jampack-fire fire
jampack_run jampack-fire2 fire2
echo "-- constant pressure P = $P"
lammps_run lammps-cg-box-relax cg "fix relax all box/relax iso $P vmax 0.001"
jampack_run jampack-cg-pressure cg --ensemble pressure --pressure "$P"
jampack_run jampack-fire-pressure fire --ensemble pressure --pressure "$P"
