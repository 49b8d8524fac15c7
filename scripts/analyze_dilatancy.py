#!/usr/bin/python3
"""Dilatancy of PD packings under constant-pressure AQS: main Fig. 2c-d, the PD points of
Fig. 3c-d, the amount of dilation (SI "Additional data for the dilatancy effect") and Table S1's
PD steady-state row from constant pressure, for packings jammed at two phi_j.

usage: analyze_dilatancy.py DIR OUT_PREFIX     (OUT_PREFIX.csv, OUT_PREFIX.png, stdout: markdown)

DIR/prep/<stem>_phig<G>_s<k>.txt: the packings' jamming summaries (jam_scan.sh, phi_J_mean);
DIR/scan_phig<G>/cp_<stem>_P<P>_s<k>.{csv,txt}: constant-pressure AQS of each packing at P
(rescale_scan.sh with ENSEMBLE=pressure).
Per phi_g (its packings' phi_j) and P, over the samples:
  phi_init: the packing relaxed at P before any strain (step 0: compressed from phi_j to P);
  phi_s, sigma_s, mu_s: the averaged curves' means over the last 0.2 of strain, the drift of
  <phi> across it and the SI's steadiness test (|drift| < 2e-4), sems from the samples' own
  window means (analyze_table_s1.steady);
  dilation: delta_phi = phi_init - phi_s, per sample, mean and sem.
Independence of phi_j: phi_s and sigma_s of the two phi_g at each P, their difference in sems.
Table S1's PD row: the fits of analyze_table_s1 (declared range, bootstrap over samples) for each
phi_g; P_Y and sigma_Y at that phi_g's own mean phi_j. The PD unit of length is the mean
diameter (1 in the programs), so pressures are in the paper's epsilon / <D>^3 as they are.
Uses Debian's numpy and matplotlib (/usr/bin/python3).
"""
import csv
import glob
import os
import re
import sys

import numpy as np
from analyze_fig4 import sem
from analyze_table_s1 import bootstrap, declared_range, fits, load, steady
from jampack_summary import summary

PAPER_PD = {"P_0": 0.217, "phi_c^P": 0.656, "sigma_0": 0.021, "phi_c^sigma": 0.656, "mu_0": 0.122, "beta": 0.458}
PAPER_PHI_J = {"0.57": 0.660, "0.65": 0.689}  # Fig. 2c-d's two PD packings, by the phi_g that makes them here


def in_sems(d, e):
    return f"{d / e:+.1f}" if np.isfinite(e) and e > 0 else "- (one sample)"


def bars(rows, key):
    """Error bars of one column, 0 where a single sample gives none."""
    return np.nan_to_num([r[key] for r in rows])


def phi_j_of(prep, g):
    """[phi_j] of the packings made at phi_g = g."""
    out = []
    for path in sorted(glob.glob(os.path.join(prep, f"*_phig{g}_s*.txt"))):
        s = summary(path)
        if s.get("status") == "converged" and "phi_J_mean" in s:
            out.append(float(s["phi_J_mean"]))
    return out


def start_phis(scan):
    """{P: {seed: phi at step 0}} of the converged runs."""
    out = {}
    for path in glob.glob(os.path.join(scan, "cp_*_P*_s*.csv")):
        m = re.search(r"_P([0-9.e+-]+)_s(\d+)\.csv$", path)
        txt = path[:-4] + ".txt"
        if not m or not os.path.exists(txt) or summary(txt).get("status") != "converged":
            continue
        with open(path) as f:
            first = next(csv.DictReader(f))
        out.setdefault(float(m.group(1)), {})[int(m.group(2))] = float(first["phi"])
    return out


def branch(d, g):
    """Steady states and dilation of one phi_g: (phi_j list, pressures, steady states, rows, runs)."""
    scan = os.path.join(d, f"scan_phig{g}")
    runs = load(scan)
    starts = start_phis(scan)
    ps = [p for p in runs if len(runs[p]) >= 1]
    st = [steady(runs[p]) for p in ps]
    rows = []
    for p, s in zip(ps, st):
        init = np.array([starts[p][k] for k in sorted(starts[p])])  # by seed, as load() orders the runs
        dil = init - s["phi_per_sample"]
        rows.append({"phi_g": g, "P": p, "samples": s["samples"], "gamma_end": s["gamma_end"],
                     "phi_init": init.mean(), "phi_init_sem": sem(init), "phi_s": s["phi"], "phi_s_sem": s["phi_sem"],
                     "phi_drift": s["phi_drift"], "phi_drift_sem": s["phi_drift_sem"], "steady": s["steady"],
                     "dilation": dil.mean(), "dilation_sem": sem(dil), "sigma_s": s["sigma"], "sigma_s_sem": s["sigma_sem"],
                     "mu_s": s["mu"], "mu_s_sem": s["mu_sem"]})
    return phi_j_of(os.path.join(d, "prep"), g), ps, st, rows, runs


def table_s1_row(g, phij, ps, st):
    """The fits of one phi_g, or None with the reason printed."""
    if len(ps) < 3 or min(s["samples"] for s in st) < 2:
        print(f"\nphi_g {g}: fits need 3 pressures with 2 samples each; none made")
        return None
    chosen, rows = declared_range(ps, [s["phi"] for s in st])
    if chosen is None:
        print(f"\nphi_g {g}: fewer than two decades of pressure; no fits")
        return None
    lo, hi = chosen[0], 100 * chosen[0]
    f = fits(ps, st, lo, hi)
    err = bootstrap(st, ps, lo, hi, np.random.default_rng(1))
    pj = np.mean(phij)
    for k, base, c in (("P_Y", "P_0", "phi_c^P"), ("sigma_Y", "sigma_0", "phi_c^sigma")):
        f[k] = f[base] * (pj / f[c] - 1)  # the yield jump at this phi_g's own phi_j
        err[k] = float("nan")
    print(f"\nphi_g {g} (phi_j {pj:.4f}): declared fit range P in [{lo:g}, {hi:g}]"
          f"{'' if chosen[3] else ' (no candidate agreed within 20%: not the linear regime)'}; local slopes "
          + "; ".join(f"P_min {r[0]:g}: {r[1]:.4f} / {r[2]:.4f}" for r in rows))
    if len(ps) < 4:
        print("(mu_0, c, beta: three parameters through three pressures, an exact fit, no test of the form)")
    return f, err


def paper_value(k, phi_j):
    """The paper's PD value of a Table S1 quantity; P_Y and sigma_Y from its fits at phi_j."""
    if k in ("P_Y", "sigma_Y"):
        base, c = ("P_0", "phi_c^P") if k == "P_Y" else ("sigma_0", "phi_c^sigma")
        return f"{PAPER_PD[base] * (phi_j / PAPER_PD[c] - 1):.4g} (its fits at phi_j {phi_j:.4f})"
    if k == "phi_c^P - phi_c^sigma":
        return "0"
    return PAPER_PD.get(k, "-")


def report(branches):
    print("| phi_g | phi_j (mean, samples) | P | samples | gamma_end | phi_init (at P, before shear) | phi_s | drift of <phi> (last 0.2) +- sem | steady (SI: < 2e-4) | delta_phi = phi_init - phi_s | sigma_s | mu_s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for g, (phij, ps, st, rows, runs) in branches.items():
        for r in rows:
            print(f"| {g} | {np.mean(phij):.4f} ({len(phij)}) | {r['P']:g} | {r['samples']} | {r['gamma_end']:.3g} | "
                  f"{r['phi_init']:.5f} | {r['phi_s']:.5f} +- {r['phi_s_sem']:.5f} | {r['phi_drift']:+.1e} +- {r['phi_drift_sem']:.1e} | "
                  f"{'yes' if r['steady'] else 'no'} | {r['dilation']:+.5f} +- {r['dilation_sem']:.5f} | "
                  f"{r['sigma_s']:.3e} +- {r['sigma_s_sem']:.1e} | {r['mu_s']:.4f} +- {r['mu_s_sem']:.4f} |")
    gs = list(branches)
    if len(gs) == 2:
        a, b = ({r["P"]: r for r in branches[g][3]} for g in gs)
        print(f"\nSteady state against phi_j: phi_g {gs[0]} minus phi_g {gs[1]} at equal P (difference / combined sem)")
        print("\n| P | phi_s difference | in sems | sigma_s difference (relative) | in sems |")
        print("| --- | --- | --- | --- | --- |")
        for p in sorted(set(a) & set(b)):
            dphi = a[p]["phi_s"] - b[p]["phi_s"]
            ephi = np.hypot(a[p]["phi_s_sem"], b[p]["phi_s_sem"])
            ds = a[p]["sigma_s"] - b[p]["sigma_s"]
            es = np.hypot(a[p]["sigma_s_sem"], b[p]["sigma_s_sem"])
            print(f"| {p:g} | {dphi:+.5f} | {in_sems(dphi, ephi)} | {ds / b[p]['sigma_s']:+.1%} | {in_sems(ds, es)} |")
    fitted = {}
    for g, (phij, ps, st, rows, runs) in branches.items():
        r = table_s1_row(g, phij, ps, st)
        if r:
            fitted[g] = r
    if fitted:
        print("\n| quantity | " + " | ".join(f"phi_g {g} (phi_j {np.mean(branches[g][0]):.4f})" for g in fitted) + " | paper (PD, phi_j 0.689) |")
        print("| --- | " + " | ".join("---" for _ in fitted) + " | --- |")
        for k in ("P_0", "phi_c^P", "sigma_0", "phi_c^sigma", "phi_c^P - phi_c^sigma", "mu_0", "beta", "P_Y", "sigma_Y"):
            cells = []
            for g, (f, err) in fitted.items():
                cells.append(f"{f[k]:.4g}" + (f" +- {err[k]:.2g}" if np.isfinite(err[k]) else ""))
            print(f"| {k} | " + " | ".join(cells) + f" | {paper_value(k, np.mean(branches[max(fitted)][0]))} |")
    return fitted


def plot(branches, fitted, prefix):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 3, figsize=(15, 8))
    styles = dict(zip(sorted(branches), ("--", "-")))
    for g, (phij, ps, st, rows, runs) in branches.items():
        for i, p in enumerate(ps):
            n = min(len(s["gamma"]) for s in runs[p])
            gam = runs[p][0]["gamma"][:n]
            lab = f"P = {p:g}, phi_j {np.mean(phij):.3f}"
            ax[0, 0].plot(gam, np.mean([s["phi"][:n] for s in runs[p]], axis=0), styles[g], color=f"C{i}", lw=1, label=lab)
            ax[0, 1].plot(gam, np.mean([s["sigma"][:n] for s in runs[p]], axis=0), styles[g], color=f"C{i}", lw=1, label=lab)
        ax[0, 0].axhline(np.mean(phij), ls=styles[g], color="k", lw=0.6)  # the packings' phi_j
        pr = np.array([r["P"] for r in rows])
        m = "s" if styles[g] == "-" else "o"
        lab = f"phi_j {np.mean(phij):.4f} (phi_g {g})"
        ax[0, 2].errorbar([r["phi_s"] for r in rows], pr, xerr=bars(rows, "phi_s_sem"), fmt=m, mfc="none", label=lab)
        ax[1, 0].errorbar(pr, [r["mu_s"] for r in rows], yerr=bars(rows, "mu_s_sem"), fmt=m, mfc="none", label=lab)
        ax[1, 1].errorbar(pr, [r["dilation"] for r in rows], yerr=bars(rows, "dilation_sem"), fmt=m, mfc="none", label=lab)
        ax[1, 2].errorbar(pr, [r["sigma_s"] for r in rows], yerr=bars(rows, "sigma_s_sem"), fmt=m, mfc="none", label=lab)
    pp = np.logspace(-5, -1.5, 60)
    ax[0, 2].plot(PAPER_PD["phi_c^P"] * (1 + pp / PAPER_PD["P_0"]), pp, "k:", lw=1, label="paper PD fit")
    for g, (f, err) in fitted.items():
        ax[1, 0].plot(pp, f["mu_0"] - f["c"] * pp ** f["beta"], styles[g], color="gray", lw=0.8)
    ax[1, 2].plot(pp, PAPER_PD["sigma_0"] * pp / PAPER_PD["P_0"] * PAPER_PD["phi_c^P"] / PAPER_PD["phi_c^sigma"], "k:", lw=1,
                  label="paper PD fits")
    ax[0, 0].set(xlabel="gamma", ylabel="<phi>", title="Fig. 2c: density under constant-pressure shear (black: phi_j)")
    ax[0, 1].set(xlabel="gamma", ylabel="<sigma_xz>", yscale="log", title="Fig. 2d: shear stress")
    ax[0, 2].set(xlabel="phi_s", ylabel="P_s", yscale="log", title="Fig. 3c: steady-state density against P_s")
    ax[1, 0].set(xlabel="P_s", ylabel="mu_s", xscale="log", title="Fig. 3d: mu_s = mu_0 - c P^beta")
    ax[1, 1].set(xlabel="P", ylabel="phi_init - phi_s", xscale="log", title="amount of dilation")
    ax[1, 2].set(xlabel="P_s", ylabel="sigma_s", xscale="log", yscale="log", title="Fig. 3c inset: sigma_s against P_s")
    for a in ax.flat:
        a.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=110)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: analyze_dilatancy.py DIR OUT_PREFIX")
    d, prefix = sys.argv[1:]
    gs = sorted(re.search(r"scan_phig([0-9.]+)$", p).group(1) for p in glob.glob(os.path.join(d, "scan_phig*")))
    branches = {g: branch(d, g) for g in gs}
    branches = {g: b for g, b in branches.items() if b[1]}
    if not branches:
        sys.exit(f"analyze_dilatancy.py: no finished constant-pressure runs under {d}/scan_phig*")
    fitted = report(branches)
    keys = ("phi_g", "P", "samples", "gamma_end", "phi_init", "phi_init_sem", "phi_s", "phi_s_sem", "phi_drift", "phi_drift_sem",
            "steady", "dilation", "dilation_sem", "sigma_s", "sigma_s_sem", "mu_s", "mu_s_sem")
    with open(prefix + ".csv", "w") as out:
        out.write("phi_j," + ",".join(keys) + "\n")
        for g, (phij, ps, st, rows, runs) in branches.items():
            for r in rows:
                out.write(f"{np.mean(phij):.6g}," + ",".join(str(int(r[k])) if k == "steady" else f"{r[k]:.8g}" if k != "phi_g" else r[k]
                                                         for k in keys) + "\n")
    plot(branches, fitted, prefix)


if __name__ == "__main__":
    main()
