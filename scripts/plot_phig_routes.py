#!/usr/bin/env python3
"""PD phi_j against phi_g for several preparation routes on one plot (docs/reproduction.md).

  scripts/plot_phig_routes.py OUT.png LABEL=summary.csv [LABEL=summary.csv ...] [--target PHI ...]

Each summary.csv is one written by scripts/analyze_jam_scan.py (columns value = phi_g, phi_J,
status); every converged sample is a point, and the mean of each phi_g a line. --target draws
horizontal lines (the paper's phi_j of Fig. 2c-d).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    out, targets, routes = args[0], [], []
    it = iter(args[1:])
    for a in it:
        if a == "--target":
            targets.append(float(next(it)))
        else:
            label, _, path = a.partition("=")
            routes.append((label, path))
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for (label, path), marker in zip(routes, "osd^v"):
        by_g = defaultdict(list)
        with open(path) as f:
            for row in csv.DictReader(f):
                if row["status"] == "converged" and row["value"] not in ("", "-"):
                    by_g[float(row["value"])].append(float(row["phi_J"]))
        gs = sorted(by_g)
        line, = ax.plot(gs, [sum(by_g[g]) / len(by_g[g]) for g in gs], marker + "-", label=label)
        for g in gs:
            ax.plot([g] * len(by_g[g]), by_g[g], marker, color=line.get_color(), alpha=0.4, ms=4)
    for t in targets:
        ax.axhline(t, color="grey", ls=":", lw=1)
    ax.set_xlabel(r"$\phi_g$ (swap-equilibrated hard spheres)")
    ax.set_ylabel(r"$\phi_j$ (SI search from the state)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    main()
