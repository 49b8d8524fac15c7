#!/usr/bin/python3
"""Plot a jampack-shear CSV: shear stress and Z_NR (and pressure) against strain.

usage: plot_shear.py shear.csv out.png
Uses Debian's matplotlib (run with /usr/bin/python3).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, out):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    gamma = [float(r["gamma"]) for r in rows]
    sigma = [float(r["shear_stress"]) for r in rows]
    pressure = [float(r["pressure"]) for r in rows]
    z_nr = [float(r["Z_NR"]) for r in rows]
    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
    a.plot(gamma, sigma, "o-", ms=2, label=r"$\sigma_{xz}$")
    a.plot(gamma, pressure, "s-", ms=2, alpha=0.6, label="$P$")
    a.set_yscale("symlog", linthresh=1e-12)
    a.set_ylabel(r"stress ($\epsilon/D^3$)")
    a.legend()
    b.plot(gamma, z_nr, "o-", ms=2, color="C2")
    b.axhline(6, ls="--", color="gray", lw=1, label="$Z_{iso} = 2d$")
    b.set_xlabel(r"strain $\gamma$")
    b.set_ylabel("$Z_{NR}$")
    b.legend()
    fig.suptitle(path)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plot: {out}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
