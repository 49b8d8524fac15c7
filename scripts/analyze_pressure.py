#!/usr/bin/python3
"""Tables and fits of the constant-pressure validation (scripts/validate_pressure.sh).

usage: analyze_pressure.py [out/validation] [plot.png]   (PLOT_LABELS="a b" limits the plot;
       FIT_PMIN / FIT_PMAX limit the fits to runs with FIT_PMIN <= P <= FIT_PMAX)

Reads cp_<label>_<P>.txt summaries (and .csv series) and prints markdown: one row per run
(phi_initial, phi_s, dilation phi_initial - phi_s, sigma_xz_s, mu_s, steps, wall time), then the
fits of the paper over *every* run in the pressure range, whether or not the program's drift
test declared it steady (the "steady" column; at gamma_max = 0.5 none passed it): the window
means over gamma >= 0.3 stand in for the steady state.
  mu_s = mu_0 - c P^beta           (least squares; beta on a fine grid, mu_0 and c linear)
  P_s  = P_0 (phi_s / phi_c - 1)   (linear least squares in phi_s)
The fits depend on the pressure range (docs/validation.md gives P <= 1e-3 and P >= 1e-3).
Pressures in epsilon / D_small^3; "x1.728" converts to epsilon / <D>^3, the unit the paper's BD
pressures appear to use (docs/units.md, where that basis is questioned).
Uses Debian's numpy and matplotlib (/usr/bin/python3).
"""
import glob
import os
import sys

import numpy as np
from jampack_summary import summary


def runs(folder):
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "cp_*.txt"))):
        name = os.path.basename(path)[3:-4]
        label, p = name.rsplit("_", 1)
        s = summary(path)
        if "status" not in s:
            continue
        rows.append((label, float(p), s, path[:-4] + ".csv"))
    return rows


def window(csv, start=0.3, blocks=5):
    """Mean, 5-block standard error and fitted drift across the window of each series, as
    observables/steady_state.hpp computes them."""
    d = np.genfromtxt(csv, delimiter=",", names=True, dtype=None, encoding=None)
    g = d["gamma"]
    keep = g >= start
    out = {}
    for key in ("phi", "pressure", "shear_stress", "mu"):
        y = d[key][keep]
        gg = g[keep]
        m = y.mean()
        b = np.array([c.mean() for c in np.array_split(y, blocks)])
        sem = np.sqrt(np.sum((b - m) ** 2) / (blocks - 1) / blocks)
        slope = np.polyfit(gg, y, 1)[0] if len(gg) > 1 else 0.0
        out[key] = (m, sem, slope * (gg[-1] - gg[0]))
    return out


def fnum(s, key, fmt="%.5f"):
    return fmt % float(s[key]) if key in s else "-"


def fit_mu(p, mu):
    best = None
    for beta in np.linspace(0.05, 1.5, 2901):
        a = np.vstack([np.ones_like(p), -p**beta]).T
        coef, *_ = np.linalg.lstsq(a, mu, rcond=None)
        r = np.sum((a @ coef - mu) ** 2)
        if best is None or r < best[0]:
            best = (r, coef[0], coef[1], beta)
    return best


def main(folder, png):
    rows = runs(folder)
    print("| packing | P | phi_initial | phi_s (window mean +- sem) | drift of phi | dilation phi_initial - phi_s | "
          "sigma_xz_s | mu_s | peak mu (at gamma) | steady (program) | steps | wall s | status |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    steady = []
    for label, p, s, csv in sorted(rows, key=lambda r: (r[0], -r[1])):
        w = window(csv)
        phi, sig, mu = w["phi"], w["shear_stress"], w["mu"]
        dil = float(s["phi_initial"]) - phi[0]
        print(f"| {label} | {p:g} | {float(s['phi_initial']):.5f} | {phi[0]:.5f} +- {phi[1]:.1g} | {phi[2]:+.1g} | "
              f"{dil:+.5f} | {sig[0]:.3g} +- {sig[1]:.1g} | {mu[0]:.4f} +- {mu[1]:.1g} | "
              f"{float(s['mu_peak']):.3f} ({float(s['mu_peak_gamma']):.3f}) | {s.get('steady_state', '-')} | "
              f"{s.get('steps', '-')} | {float(s['wall_s']):.0f} | {s['status']} |")
        steady.append((label, p, phi[0], w["pressure"][0], mu[0]))
    pmin = float(os.environ.get("FIT_PMIN", "0"))
    pmax = float(os.environ.get("FIT_PMAX", "inf"))
    steady = [r for r in steady if pmin <= r[1] <= pmax]
    if pmin > 0 or pmax < float("inf"):
        print(f"\nfits over {pmin:g} <= P <= {pmax:g} only ({len(steady)} runs)")
    groups = {"all": steady}
    for r in steady:
        groups.setdefault(r[0].split("_")[0], []).append(r)
    for name, runs_ in groups.items():
        if len(runs_) < 3:
            continue
        p = np.array([r[3] for r in runs_])
        mu = np.array([r[4] for r in runs_])
        phi = np.array([r[2] for r in runs_])
        r, mu0, c, beta = fit_mu(p, mu)
        a = np.vstack([np.ones_like(p), -(p * 1.728) ** 0.453]).T
        (mu0f, cf), *_ = np.linalg.lstsq(a, mu, rcond=None)
        print(f"\n{name} ({len(runs_)} runs): mu_s = mu_0 - c P^beta: mu_0 = {mu0:.4f}, c = {c:.4f}, beta = {beta:.3f} "
              f"(rms residual {np.sqrt(r / len(p)):.2g}); with the paper's beta = 0.453 (P in epsilon/<D>^3): "
              f"mu_0 = {mu0f:.4f}, c = {cf:.3f}. Paper BD: mu_0 = 0.113, beta = 0.453")
        sl, b = np.polyfit(phi, p, 1)
        print(f"{name}: P_s = P_0 (phi_s / phi_c - 1): phi_c = {-b / sl:.4f}, P_0 = {-b:.4f} (x1.728 = {-1.728 * b:.4f} in "
              f"epsilon/<D>^3). Paper BD: P_0 = 0.261, phi_c = 0.647")
    if png and rows:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        only = os.environ.get("PLOT_LABELS", "").split()
        for label, p, s, csv in rows:
            if not os.path.exists(csv) or (only and label not in only):
                continue
            d = np.genfromtxt(csv, delimiter=",", names=True, dtype=None, encoding=None)
            a1.plot(d["gamma"], d["phi"], lw=1, label=f"{label} P={p:g}")
            a2.plot(d["gamma"], d["shear_stress"] / p, lw=1)
        a1.set_xlabel(r"$\gamma$")
        a1.set_ylabel(r"$\phi$")
        a1.legend(fontsize=6)
        a2.set_xlabel(r"$\gamma$")
        a2.set_ylabel(r"$\sigma_{xz}/P$")
        fig.tight_layout()
        fig.savefig(png, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/validation", sys.argv[2] if len(sys.argv) > 2 else None)
