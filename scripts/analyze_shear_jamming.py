#!/usr/bin/python3
"""Main Fig. 1 from `scripts/reproduce.sh fig1`: constant-volume AQS of mechanically annealed
packings (phi_J < phi < phi_j). Per sample: gamma_j, the first strain with sigma_xz above the
SI's threshold (1e-11 for BD), and Z_NR beyond it: the paper finds every annealed sample
shear-jams at gamma_j > gamma_max = 0.07 with Z_NR > 2d = 6 after.

usage: analyze_shear_jamming.py DIR [plot.png]   (reads DIR/shear_<phi_a>.txt and _k.csv)
"""
import glob
import os
import sys

import numpy as np
from jampack_summary import summary


def main():
    folder = sys.argv[1]
    print("| phi_a | sample | start (P at step 0) | gamma_j | Z_NR at the end | fraction of steps beyond gamma_j + 0.01 with Z_NR > 6 | status |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    curves = {}
    for path in sorted(glob.glob(os.path.join(folder, "shear_*.txt"))):
        pa = os.path.basename(path)[len("shear_"):-4]
        s = summary(path)
        k = 0
        while f"sample_{k}_status" in s:
            gj = float(s.get(f"sample_{k}_gamma_j", "nan"))
            csv = os.path.join(folder, f"shear_{pa}_{k}.csv")
            frac, start = float("nan"), "-"
            if os.path.exists(csv):
                d = np.genfromtxt(csv, delimiter=",", names=True, dtype=None, encoding=None)
                curves.setdefault(pa, []).append(d)
                p0 = d["pressure"][0]
                start = f"jammed ({p0:.1e}): no shear jamming" if p0 > 1e-11 else f"unjammed ({p0:.0e})"
                after = d["gamma"] > gj + 0.01
                if np.isfinite(gj) and after.any():
                    frac = np.mean(d["Z_NR"][after] > 6)
            print(f"| {pa} | {k} | {start} | {gj:.4f} | {float(s.get(f'sample_{k}_Z_NR', 'nan')):.3f} | {frac:.2f} | {s[f'sample_{k}_status']} |")
            k += 1
    if len(sys.argv) > 2 and curves:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, len(curves), figsize=(4 * len(curves), 6), squeeze=False)
        for c, (pa, ds) in enumerate(sorted(curves.items())):
            for d in ds:
                ax[0][c].plot(d["gamma"], d["shear_stress"], lw=0.7)  # symlog: a jammed start can have sigma_xz < 0
                ax[1][c].plot(d["gamma"], d["Z_NR"], lw=0.7)
            ax[0][c].set_yscale("symlog", linthresh=1e-11)
            ax[0][c].axhline(1e-11, color="k", ls=":", lw=0.8)
            ax[0][c].set_title(f"annealed at phi_a = {pa}")
            ax[1][c].axhline(6, color="k", ls=":", lw=0.8)
            ax[1][c].set_xlabel("gamma")
        ax[0][0].set_ylabel("sigma_xz")
        ax[1][0].set_ylabel("Z_NR")
        fig.tight_layout()
        fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
