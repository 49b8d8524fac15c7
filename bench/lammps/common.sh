# Shared by bench/lammps/run.sh and compare_aqs.sh (source it): the tabulated harmonic pair and
# the head of every LAMMPS input on a jampack BD packing.

# write_harmonic_table <file>: V(r) = (1/2)(1 - r/D)^2 and -dV/dr = (1 - r/D)/D on 20000 points
# of [1e-3 D, D (1 + eps)] for the three BD pairs, eps = $TABLE_EPS (default 4e-14). LAMMPS has no
# harmonic/cut style in Debian's build; `pair_style table spline` interpolates the tabulated
# quadratic to ~1e-14. The pair cutoff is the table's end (pair_coeff gives no cutoff), and
# LAMMPS aborts with "Pair distance > table outer cutoff" when a pair lies within an ulp or two
# of it (its table index rounds up to the last point). Pairs do gather there: in FIRE runs of
# compare_aqs.sh at N = 2000 the abort came, within 1-5 strain steps, on a BD 2-2 pair exactly one
# ulp inside the end, whatever the end (D, D (1 + 4e-15) or D (1 + 4e-14)) and whether the table
# was 0 past D or continued the quadratic there (as now, so that a pair just past contact is
# pulled back towards it rather than pushed out). The end is therefore a parameter: eps = 4e-14
# ran every row but one (FIRE without its half step back), and compare_aqs.sh retries an aborted
# row once with TABLE_EPS=4e-13, under a name that says so. The potential differs from the
# harmonic one only in (D, D (1 + eps)): V <= eps^2 / 2 and a pull of at most eps / D (4e-14 is a
# few times the force tolerance 1e-14, on pairs within 4e-14 D of contact; LAMMPS minimizes its
# own potential to the tolerance, so the cost per step is unaffected).
write_harmonic_table() {
  python3 - "$1" "${TABLE_EPS:-4e-14}" <<'PY'
import sys
points = 20000
eps = float(sys.argv[2])
with open(sys.argv[1], "w") as out:
    out.write("# harmonic V(r) = (1/2)(1 - r/D)^2 for r < D, continued to D (1 + eps) (jampack bench/lammps/common.sh)\n")
    for name, d in (("BD11", 1.0), ("BD12", 1.2), ("BD22", 1.4)):
        rlo, rhi = 1e-3 * d, d * (1 + eps)
        assert rhi > d
        out.write(f"\n{name}\nN {points} R {rlo!r} {rhi!r}\n\n")
        for k in range(points):
            r = rlo + (rhi - rlo) * k / (points - 1)
            delta = 1.0 - r / d  # continued past D: see above
            out.write(f"{k + 1} {r!r} {0.5 * delta * delta!r} {delta / d!r}\n")
PY
}

# require_lammps <script name>: exits 0 (skipping) with the install command when $LMP (default
# lmp) is not on PATH; REQUIRE_LAMMPS=1 makes that an error (exit 1) instead.
require_lammps() {
  local lmp=${LMP:-lmp}
  command -v "$lmp" > /dev/null 2>&1 && return 0
  cat >&2 <<MSG
$1: LAMMPS ('$lmp') is not installed, so there is nothing to compare with.
  Install Debian's serial build:  sudo apt-get update && sudo apt-get install -y lammps   (provides lmp)
  or point LMP at another binary:  LMP=/path/to/lmp $1 ...
MSG
  if [ "${REQUIRE_LAMMPS:-0}" = 1 ]; then exit 1; fi
  echo "$1: skipped (no LAMMPS)" >&2
  exit 0
}

# box_length <packing.data> <lo-hi keyword, e.g. zlo>: the box length at full precision (awk's
# print keeps 6 digits, which put the LAMMPS strain step off by 2.5e-6 relative).
box_length() {
  python3 - "$1" "$2" <<'PY'
import sys
for line in open(sys.argv[1]):
    w = line.split()
    if len(w) >= 4 and w[2] == sys.argv[2]:
        print(repr(float(w[1]) - float(w[0])))
        break
else:
    sys.exit(f"box_length: no '{sys.argv[2]}' line in {sys.argv[1]}")
PY
}

# lammps_head <packing.data> <table>: units, the packing, the tabulated pair (cutoff: the table's
# outer end, see write_harmonic_table), a Verlet list of skin 0.1 checked every step (jampack's
# default skin).
lammps_head() {
  cat <<IN
units lj
atom_style sphere
boundary p p p
read_data $1
pair_style table spline 20000
pair_coeff 1 1 $2 BD11
pair_coeff 1 2 $2 BD12
pair_coeff 2 2 $2 BD22
neighbor 0.1 bin
neigh_modify delay 0 every 1 check yes
IN
}

# provenance <build-dir>: what a timing needs said with it (date, CPU, commit, build flags, load),
# one line each, for the head of a comparison's output (docs/performance.md). `provenance_end`
# closes it with the date and load at the end.
provenance() {
  local here
  here=$(dirname "${BASH_SOURCE[0]}")
  echo "date $(date -u +%FT%TZ)"
  echo "cpu $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores, $(grep -m1 -o -w avx512f /proc/cpuinfo || echo 'no avx512f'))"
  echo "commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$here" diff --quiet 2>/dev/null || echo ' + working tree')"
  echo "build $1: $(sed -n 's/^JAMPACK_NATIVE:BOOL=/JAMPACK_NATIVE=/p' "$1/CMakeCache.txt" 2>/dev/null) $(sed -n 's/^CMAKE_CXX_FLAGS:STRING=/CXXFLAGS=/p' "$1/CMakeCache.txt" 2>/dev/null)"
  echo "load $(cut -d' ' -f1-3 /proc/loadavg)"
}
provenance_end() { echo "end $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)"; }
