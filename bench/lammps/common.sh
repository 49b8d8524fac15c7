# Shared by bench/lammps/run.sh and compare_aqs.sh (source it): the tabulated harmonic pair and
# the head of every LAMMPS input on a jampack BD packing.

# write_harmonic_table <file>: V(r) = (1/2)(1 - r/D)^2 and -dV/dr = (1 - r/D)/D on 20000 points of
# [1e-3 D, D] for the three BD pairs (LAMMPS has no harmonic/cut style; `pair_style table spline`
# interpolates the tabulated quadratic to ~1e-14).
write_harmonic_table() {
  python3 - "$1" <<'PY'
import sys
points = 20000
with open(sys.argv[1], "w") as out:
    out.write("# harmonic V(r) = (1/2)(1 - r/D)^2 for r < D (jampack bench/lammps/common.sh)\n")
    for name, d in (("BD11", 1.0), ("BD12", 1.2), ("BD22", 1.4)):
        rlo = 1e-3 * d
        out.write(f"\n{name}\nN {points} R {rlo!r} {d!r}\n\n")
        for k in range(points):
            r = rlo + (d - rlo) * k / (points - 1)
            delta = 1.0 - r / d
            out.write(f"{k + 1} {r!r} {0.5 * delta * delta!r} {delta / d!r}\n")
PY
}

# lammps_head <packing.data> <table>: units, the packing, the tabulated pair, a Verlet list of
# skin 0.1 checked every step (jampack's default skin).
lammps_head() {
  cat <<IN
units lj
atom_style sphere
boundary p p p
read_data $1
pair_style table spline 20000
pair_coeff 1 1 $2 BD11 1.0
pair_coeff 1 2 $2 BD12 1.2
pair_coeff 2 2 $2 BD22 1.4
neighbor 0.1 bin
neigh_modify delay 0 every 1 check yes
IN
}
