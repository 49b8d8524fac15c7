#!/usr/bin/python3
"""Main Fig. 1 from `scripts/reproduce.sh fig1`: constant-volume AQS of mechanically annealed
packings (phi_J < phi < phi_j). Per sample: gamma_j, the first strain with sigma_xz above the
SI's threshold (1e-11 for BD), and Z_NR beyond it: the paper finds every annealed sample
shear-jams at gamma_j > gamma_max = 0.07 with Z_NR > 2d = 6 after.

From the same runs: SI Fig. S3, the friction mu = sigma_xz / P against gamma - gamma_j (per
sample and the sample mean at a few offsets), and main Fig. 1d, the energy per particle against
Z_NR along the shear beyond gamma_j (a shear-jammed packing sits on the compression branch
E(Z_NR) of an isotropically jammed one).

usage: analyze_shear_jamming.py DIR [plot.png]   (reads DIR/shear_<phi_a>.txt and _k.csv, or
       shear_<phi_a>.csv for a run of one input; with
       plot.png also writes plot_s3.png and plot_pe_znr.png)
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
    jammed_after = {}  # phi_a -> [(series, gamma_j)], gamma_j NaN where the sample never shear-jammed
    for path in sorted(glob.glob(os.path.join(folder, "shear_*.txt"))):
        pa = os.path.basename(path)[len("shear_"):-4]
        s = summary(path)
        k = 0
        while f"sample_{k}_status" in s:
            gj = float(s.get(f"sample_{k}_gamma_j", "nan"))
            csv = os.path.join(folder, f"shear_{pa}_{k}.csv")
            if not os.path.exists(csv) and k == 0 and f"sample_1_status" not in s:
                csv = os.path.join(folder, f"shear_{pa}.csv")  # one input: no sample suffix
            frac, start = float("nan"), "-"
            if os.path.exists(csv):
                d = np.genfromtxt(csv, delimiter=",", names=True, dtype=None, encoding=None)
                curves.setdefault(pa, []).append(d)
                p0 = d["pressure"][0]
                # a start jammed already has no shear jamming to measure from
                jammed_after.setdefault(pa, []).append((d, gj if p0 <= 1e-11 else float("nan")))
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
    friction_table(jammed_after)
    if len(sys.argv) > 2 and jammed_after:
        friction_plots(jammed_after, sys.argv[2])


OFFSETS = (0.005, 0.02, 0.05, 0.1)


def mu_at(d, gj, offset):
    """mu at the first step with gamma - gamma_j >= offset, NaN if the run stops before it."""
    k = np.nonzero(d["gamma"] - gj >= offset)[0]
    return float(d["mu"][k[0]]) if np.isfinite(gj) and len(k) else float("nan")


def friction_table(jammed_after):
    """SI Fig. S3 in numbers: the sample mean of mu at fixed distances past gamma_j."""
    print("\nSI Fig. S3: mu = sigma_xz / P at gamma - gamma_j (mean +- sem over the samples that got there)\n")
    print("| phi_a | shear-jammed samples | " + " | ".join(f"mu at +{o}" for o in OFFSETS) + " |")
    print("| --- | --- | " + " | ".join("---" for _ in OFFSETS) + " |")
    for pa, runs in sorted(jammed_after.items()):
        cells = []
        for o in OFFSETS:
            v = np.array([mu_at(d, gj, o) for d, gj in runs])
            v = v[np.isfinite(v)]
            sem = v.std(ddof=1) / np.sqrt(len(v)) if len(v) > 1 else float("nan")
            cells.append(f"{v.mean():.4f} +- {sem:.4f} ({len(v)})" if len(v) else "-")
        n = sum(1 for _, gj in runs if np.isfinite(gj))
        print(f"| {pa} | {n} of {len(runs)} | " + " | ".join(cells) + " |")


def friction_plots(jammed_after, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    stem = png[:-4] if png.endswith(".png") else png
    fig, ax = plt.subplots(figsize=(5, 4))
    fig2, ax2 = plt.subplots(figsize=(5, 4))
    for c, (pa, runs) in enumerate(sorted(jammed_after.items())):
        color = f"C{c}"
        for i, (d, gj) in enumerate(runs):
            if not np.isfinite(gj):
                continue
            after = d["gamma"] > gj
            ax.plot(d["gamma"][after] - gj, d["mu"][after], color=color, lw=0.6, alpha=0.7,
                    label=f"phi_a = {pa}" if i == 0 else None)
            ax2.semilogy(d["Z_NR"][after], d["energy_per_particle"][after], ".", ms=2, color=color,
                         label=f"phi_a = {pa}" if i == 0 else None)
    ax.set_xscale("log")
    ax.set_xlabel("gamma - gamma_j")
    ax.set_ylabel("mu = sigma_xz / P")
    ax.set_title("SI Fig. S3: friction past shear jamming")
    ax2.set_xlabel("Z_NR")
    ax2.set_ylabel("energy per particle")
    ax2.set_title("Fig. 1d: energy against Z_NR under shear")
    for a in (ax, ax2):
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(stem + "_s3.png", dpi=110)
    fig2.tight_layout()
    fig2.savefig(stem + "_pe_znr.png", dpi=110)


if __name__ == "__main__":
    main()
