#!/usr/bin/python3
"""Main Fig. 3a (one steady-state EOS for both protocols) from `scripts/reproduce.sh fig3a`:
constant-volume runs at fixed phi give a steady pressure P_s^CV (the sample-averaged <P> over
the last 0.2 of strain); the constant-pressure scan gives phi_s^CP(P). The paper's claim is
that both lie on one EOS: |phi - phi_s^CP(P_s^CV)| <= 1e-3, with phi_s^CP interpolated linearly
in P between the two scanned pressures around P_s^CV (the steady-state EOS is close to linear,
P_s = P_0 (phi_s / phi_c - 1); interpolating in log P instead moves phi_s^CP by up to 4e-3
between the scan's pressures 3e-3 and 1e-2, so the scan must be dense where it is compared).

usage: analyze_fig3a.py CV_DIR CP[,CP...] [plot.png]     (markdown on stdout)

Each CP is a constant-pressure scan's folder (its per-run CSVs), or the table_s1.csv that
analyze_table_s1.py wrote from one (P, phi_s, phi_s_sem per pressure: what docs/data keeps);
several, separated by commas, are merged (a pressure found twice is an error).
"""
import csv
import os
import sys

import numpy as np
from analyze_table_s1 import load, steady


def constant_pressure_eos(sources):
    """[(P, phi_s, phi_s sem)] of the constant-pressure scans, from their runs or table_s1.csv."""
    rows = []
    for source in sources.split(","):
        if os.path.isfile(source):
            with open(source) as f:
                rows += [(float(r["P"]), float(r["phi_s"]), float(r["phi_s_sem"])) for r in csv.DictReader(f)
                         if int(r["samples"]) >= 2]
        else:
            cp = load(source)
            rows += [(p, s["phi"], s["phi_sem"]) for p, s in ((p, steady(cp[p])) for p in cp if len(cp[p]) >= 2)]
    pressures = [p for p, _, _ in rows]
    if len(set(pressures)) != len(pressures):
        sys.exit(f"analyze_fig3a.py: a pressure appears in more than one of {sources}")
    return sorted(rows)


def main():
    cv = load(sys.argv[1], prefix="cv", control="phi")
    cps = constant_pressure_eos(sys.argv[2])
    if len(cps) < 2:
        sys.exit(f"analyze_fig3a.py: {sys.argv[2]} holds fewer than two constant-pressure steady states")
    pressures = np.array([p for p, _, _ in cps])
    phis = np.array([f for _, f, _ in cps])
    print("| phi (CV) | samples | P_s^CV (<P>, last 0.2) | drift of <P> | phi_s^CP at P_s^CV | phi - phi_s^CP | within 1e-3 |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    for phi, runs in cv.items():
        if len(runs) < 2:
            continue
        s = steady(runs, keys=("pressure", "sigma", "mu"))
        p = s["pressure"]
        inside = pressures.min() <= p <= pressures.max()
        phi_cp = np.interp(p, pressures, phis) if inside else float("nan")
        d = phi - phi_cp
        rows.append((phi, p, s["pressure_sem"]))
        print(f"| {phi:.3f} | {s['samples']} | {p:.4e} +- {s['pressure_sem']:.1e} | {s['pressure_drift']:+.1e} | "
              f"{phi_cp:.5f} | {d:+.5f} | {'yes' if abs(d) <= 1e-3 else ('outside the CP scan' if not inside else 'no')} |")
    if len(sys.argv) > 3:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.errorbar(phis, pressures, xerr=[e for _, _, e in cps], fmt="o", color="C2", label="constant pressure")
        if rows:
            f, p, e = np.array(rows).T
            ax.errorbar(f, p, yerr=e, fmt="s", color="C3", label="constant volume")
        ax.set_yscale("log"); ax.set_xlabel("phi_s"); ax.set_ylabel("P_s"); ax.legend()
        ax.set_title("steady states of both protocols (Fig. 3a)")
        fig.tight_layout()
        fig.savefig(sys.argv[3], dpi=110)


if __name__ == "__main__":
    main()
