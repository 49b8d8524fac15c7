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
#   - constant pressure P (default 1e-3): LAMMPS CG with `fix box/relax iso P vmax 0.001` (with
#     BOX_RELAX_GRID=1 also vmax 0.01, 1e-4 and nreset 1, each with the quadratic and the
#     backtrack line search), LAMMPS FIRE (timestep 0.05) at fixed volume with a secant search on
#     the volume around it (lammps_secant_run; box/relax does not converge here), jampack CG and
#     FIRE minimizing the enthalpy; the exit test adds |P - P*|/P* < 1e-4.
# FIRE_GRID=1 adds LAMMPS FIRE at timestep 0.02 and 0.1 (tmax 10), at tmax 20, and without its
# half step back.
# Every LAMMPS step repeats `minimize` until it meets the exit test (REPEATS, below). ROWS=<regex>
# runs only the rows whose name matches (e.g. ROWS=fire).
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
failed=0
work=$(mktemp -d)
[ -n "${KEEP_WORK:-}" ] && echo "work directory: $work" >&2 || trap 'rm -rf "$work"' EXIT
"$build/bin/bench-write-packing" relaxed "$n" "$work/packing.data" > /dev/null
gmax=$(python3 -c "print($steps * 1e-4)")
lz=$(box_length "$work/packing.data" zlo)
dxz=$(python3 -c "print(repr(1e-4 * $lz))")

write_harmonic_table "$work/harmonic.table"

# summarize_lammps log name: one row per LAMMPS run (the start relaxation is not counted).
summarize_lammps() {
  python3 - "$1" "$2" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
# one segment per strain step (the first is the start relaxation); a segment holds its repeats
segments = re.split(r"^STEP_END$", text, flags=re.M)[:-1][1:]
t = e = repeats = fails = 0
worst_f = worst_p = 0.0
stops = set()
for seg in segments:
    loops = [float(x) for x in re.findall(r"Loop time of (\S+) on", seg)]
    cpu = [float(c) / 100 for c in re.findall(r"(\S+)% CPU use", seg)]
    t += sum(l * c for l, c in zip(loops, cpu))
    e += sum(int(b) for a, b in re.findall(r"Iterations, force evaluations = (\d+) (\d+)", seg))
    repeats += len(loops)
    fm, pe = (float(x) for x in re.findall(r"^CHECK (\S+) (\S+)", seg, re.M)[-1])
    worst_f, worst_p = max(worst_f, fm), max(worst_p, pe)
    fails += not (fm < 1e-14 and pe < 1e-4)
    stops.update(re.findall(r"Stopping criterion = (.*)", seg))
n = len(segments)
print(f"{sys.argv[2]:<22} steps {n:3d}  cpu_s/step {t/n:.4f}  evals/step {e/n:8.0f}  us/eval {1e6*t/e:7.1f}  "
      f"max_force(worst) {worst_f:.2e}  not_converged {fails}  pressure_error(worst) {worst_p:.1e}  "
      f"minimize/step {repeats/n:.2f}  stops: {sorted(stops)}")
PY
}

# run_lammps_input name caller args...: runs in.<name>, summarizes it; on an abort reports the row
# and, where the abort is the table's end (see common.sh), reruns the case once with the table
# ending at D (1 + 4e-13), under the name <name>[table+4e-13].
run_lammps_input() {
  local name=$1 caller=$2
  shift 2
  if (cd "$work" && "$lmp" -in "in.$name" -log "log.$name" -screen none > /dev/null 2>&1); then
    summarize_lammps "$work/log.$name" "$name"
    return 0
  fi
  local error
  error=$(grep -m1 '^ERROR' "$work/log.$name" || echo "no ERROR line")
  local done_steps
  done_steps=$(( $(grep -c '^STEP_END$' "$work/log.$name" || true) - 1 ))
  if (( done_steps < 0 )); then done_steps="0 (in the start relaxation)"; else done_steps="$done_steps steps"; fi
  printf '%-22s ABORTED after %s: %s\n' "$name" "$done_steps" "$error"
  if [[ $error == *"table outer cutoff"* && -z ${table_file:-} ]]; then
    TABLE_EPS=4e-13 write_harmonic_table "$work/harmonic-4e-13.table"
    table_file="$work/harmonic-4e-13.table" "$caller" "$name[table+4e-13]" "${@:2}"
  else
    failed=1
  fi
}

# end_of_step_loop: the LAMMPS lines that close a step's repeats (`label again`, variable k) and
# the loop over steps (`label loop`, variable i); "STEP_END" marks a step for summarize_lammps.
end_of_step_loop() {
  cat <<'IN'
next k
jump SELF again
label settled
print "STEP_END"
variable k delete
next i
jump SELF loop
IN
}

# lammps_run name min_style extra-commands [pressure]: the start relaxation, then `steps` strain
# steps. LAMMPS' minimizers can stop short of the tolerance (CG: "quadratic factors are zero",
# "linesearch alpha is zero"; box/relax: the pressure off its target), and LAMMPS' manual
# advises minimizing again in succession: each step repeats `minimize` up to $REPEATS times
# (default 20) until max |f| < 1e-14 and, with a pressure, |P - P*| / P* < 1e-4, the exit test
# of jampack's steps. Every evaluation of the repeats is counted. A LAMMPS abort is reported
# as the row and the script goes on (exit status 1 at the end).
lammps_run() {
  local name=$1 style=$2 extra=$3 p=${4:-}
  [[ $name =~ ${ROWS:-.} ]] || return 0
  local perr=0 cond='${fm} < 1e-14'
  if [ -n "$p" ]; then perr="abs(press-($p))/($p)"; cond='${fm} < 1e-14 && ${pe} < 1e-4'; fi
  cat > "$work/in.$name" <<IN
$(lammps_head "$work/packing.data" "${table_file:-$work/harmonic.table}")
thermo_style custom step pe press pxz fmax
thermo_modify format float %.17g
min_style $style
min_modify norm max
$extra
variable fm equal fmax
variable pe equal $perr
variable i loop $(( steps + 1 ))
label loop
if "\${i} > 1" then "change_box all xz delta $dxz remap units box"
variable k loop ${REPEATS:-20}
label again
minimize 0 1e-14 1000000 10000000
print "CHECK \${fm} \${pe}"
if "$cond" then "jump SELF settled"
$(end_of_step_loop)
IN
  run_lammps_input "$name" "${FUNCNAME[0]}" "$@"
}

# lammps_secant_run name min_style extra-commands pressure: constant pressure without box/relax,
# as a LAMMPS user scripts it when box/relax does not converge. Each repeat minimizes at fixed
# volume, then rescales the box isotropically (positions and the tilt with it) by a secant step
# on ln V: ln V += (P - P*) / B, where B = -dP/dlnV is the bulk modulus from the last two
# iterations (0.2 to begin with, kept when the secant is not positive; steps capped at 1e-2).
# Same exit test and counting as lammps_run.
lammps_secant_run() {
  local name=$1 style=$2 extra=$3 p=$4
  [[ $name =~ ${ROWS:-.} ]] || return 0
  cat > "$work/in.$name" <<IN
$(lammps_head "$work/packing.data" "${table_file:-$work/harmonic.table}")
thermo_style custom step pe press pxz fmax vol
thermo_modify format float %.17g
min_style $style
min_modify norm max
$extra
variable fm equal fmax
variable pe equal abs(press-($p))/($p)
variable B equal 0.2
variable i loop $(( steps + 1 ))
label loop
if "\${i} > 1" then "change_box all xz delta $dxz remap units box"
variable first equal 1
variable k loop ${REPEATS:-20}
label again
minimize 0 1e-14 1000000 10000000
print "CHECK \${fm} \${pe}"
if "\${fm} < 1e-14 && \${pe} < 1e-4" then "jump SELF settled"
variable lv equal \$(ln(vol))
variable pv equal \$(press)
if "\${first} == 0" then "variable Bs equal \$(-(v_pv-v_pprev)/(v_lv-v_lprev))" "if '\${Bs} > 0' then 'variable B equal \${Bs}'"
variable raw equal \$((v_pv-($p))/v_B)
variable dl equal \${raw}
if "\${raw} > 1e-2" then "variable dl equal 1e-2"
if "\${raw} < -1e-2" then "variable dl equal -1e-2"
variable sc equal \$(exp(v_dl/3))
change_box all x scale \${sc} y scale \${sc} z scale \${sc} xz final \$(xz*v_sc) remap units box
variable lprev equal \${lv}
variable pprev equal \${pv}
variable first equal 0
$(end_of_step_loop)
IN
  run_lammps_input "$name" "${FUNCNAME[0]}" "$@"
}

jampack_run() {  # name minimizer [extra options]
  local name=$1 m=$2
  [[ $name =~ ${ROWS:-.} ]] || return 0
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

provenance "$build"
echo "LAMMPS: $("$lmp" -h 2>/dev/null | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -1)"
echo "N $n, phi 0.66, dgamma 1e-4, $steps steps, max force component < 1e-14"
echo "-- constant volume"
lammps_run lammps-cg cg ""
lammps_run lammps-cg-forcezero cg "min_modify line forcezero"
lammps_run lammps-fire-dt0.005 fire ""
lammps_run lammps-fire-dt0.05 fire "timestep 0.05
min_modify tmax 10"
if [ "${FIRE_GRID:-0}" = 1 ]; then  # LAMMPS FIRE settings a user would try around the one above
  for opt in "timestep 0.02|tmax 10" "timestep 0.1|tmax 10" "timestep 0.05|tmax 20" "timestep 0.05|tmax 10 halfstepback no"; do
    lammps_run "lammps-fire[${opt/|/,}]" fire "${opt%%|*}
min_modify ${opt#*|}"
  done
fi
jampack_run jampack-cg cg
jampack_run jampack-fire fire
jampack_run jampack-fire2 fire2
echo "-- constant pressure P = $P"
lammps_run lammps-cg-box-relax cg "fix relax all box/relax iso $P vmax 0.001" "$P"
if [ "${BOX_RELAX_GRID:-0}" = 1 ]; then  # box/relax settings a LAMMPS user would try next
  for opt in "vmax 0.01" "vmax 0.0001" "vmax 0.001 nreset 1"; do
    for line in quadratic backtrack; do
      lammps_run "lammps-cg-box-relax[$opt,$line]" cg "fix relax all box/relax iso $P $opt
min_modify line $line" "$P"
    done
  done
fi
lammps_secant_run lammps-fire-dt0.05-secant fire "timestep 0.05
min_modify tmax 10" "$P"
jampack_run jampack-cg-pressure cg --ensemble pressure --pressure "$P"
jampack_run jampack-fire-pressure fire --ensemble pressure --pressure "$P"
provenance_end
exit "$failed"
