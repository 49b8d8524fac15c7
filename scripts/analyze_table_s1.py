#!/usr/bin/python3
"""Table S1 (steady-state rows) and SI Fig. S4 from a constant-pressure scan over samples
(scripts/reproduce/shear_scan.sh): sample-averaged steady states, the fits of the SI with a declared
and checked fit range, and errors from a bootstrap over samples.

usage: analyze_table_s1.py SCAN_DIR [OUT_PREFIX]     (OUT_PREFIX.csv, OUT_PREFIX.png, stdout: markdown)

Per pressure P (files cp_N<N>_P<P>_s<seed>.csv):
  <phi>(gamma), <sigma_xz>(gamma), <mu>(gamma): step-by-step means over the samples (the SI's
  averaged curves); the steady state is their mean over the last WINDOW = 0.2 of strain, judged
  steady when the fitted drift of <phi> across that window is below 2e-4 (SI); the drift is
  also given with its own standard error over samples (at N = 500 with 8 samples that error is
  of the order of 2e-4, so the SI's test cannot pass on noise alone: "drift within 2 sem" says
  whether the drift is distinguishable from zero); the error of a steady value is the standard
  error of the samples' own window means.
Fits (SI Eqs. S1, S2 and main text):
  P_s = P_0 (phi_s / phi_c^P - 1),  sigma_s = sigma_0 (phi_s / phi_c^sigma - 1)   (least squares
  in phi_s over the declared range), mu_s = mu_0 - c P_s^beta (all pressures; beta on a grid).
Fit range: the lowest P_min of the scan for which the local slopes dP_s/dphi_s over
[P_min, 10 P_min] and [10 P_min, 100 P_min] agree within 20%; the range is [P_min, 100 P_min].
Both slopes are printed whether or not they agree. Bootstrap: samples redrawn with replacement
at every pressure, B = 1000 times (JAMPACK_BOOTSTRAP); errors are the bootstrap standard deviations.
Pressures in epsilon / D_small^3 (D_small = 1, the BD unit of the programs), and converted to
epsilon / <D>^3 (x 1.728), the unit these fits find for the paper's BD pressures (docs/units.md).
P_Y and sigma_Y: the yield jump the fits predict at phi_j = 0.66, P_0 (0.66 / phi_c^P - 1) and
sigma_0 (0.66 / phi_c^sigma - 1).
Uses Debian's numpy and matplotlib (/usr/bin/python3).
"""
import glob
import os
import re
import sys

import numpy as np

WINDOW = 0.2
DRIFT_TOL = 2e-4
BOOT = int(os.environ.get("JAMPACK_BOOTSTRAP", 1000))
AGREE = 0.20
UNIT = 1.728  # <D>^3 of the BD model (D_small = 1): epsilon / D_small^3 -> epsilon / <D>^3 (docs/units.md)
PHI_J = 0.66  # the yield jump predicted by the fits at this phi_j (paper: sigma_Y ~ 4.8e-4, P_Y ~ 5.2e-3)
PRESSURES = ("P_0", "sigma_0", "P_Y", "sigma_Y")
PAPER = {"P_0": 0.261, "phi_c^P": 0.647, "sigma_0": 0.024, "phi_c^sigma": 0.647, "phi_c^P - phi_c^sigma": "0 (within 0.001)",
         "sigma_0/P_0": 0.092, "mu_0": 0.113, "beta": 0.453, "P_Y": 5.2e-3, "sigma_Y": 4.8e-4}


COLUMNS = {"phi": "phi", "pressure": "pressure", "sigma": "shear_stress", "mu": "mu"}


def load(folder, prefix="cp", control="P"):
    """{control value: [{"gamma": ..., "phi": ..., "pressure": ..., "sigma": ..., "mu": ...} per
    sample, sorted by seed]} from <prefix>_N<N>_<control><value>_s<seed>.csv, the relaxed start
    (step 0) dropped; runs that did not end converged are left out, with a warning."""
    runs = {}
    for path in glob.glob(os.path.join(folder, f"{prefix}_*_{control}*_s*.csv")):
        m = re.search(rf"_{control}([0-9.e+-]+)_s(\d+)\.csv$", path)
        txt = path[:-4] + ".txt"
        if not m or not os.path.exists(txt):
            continue
        if "status: converged" not in open(txt).read():
            print(f"warning: {txt} did not end converged; left out", file=sys.stderr)
            continue
        d = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
        keep = d["step"] > 0
        run = {"gamma": d["gamma"][keep]}
        run.update({k: d[c][keep] for k, c in COLUMNS.items()})
        runs.setdefault(float(m.group(1)), []).append((int(m.group(2)), run))
    return {p: [r[1] for r in sorted(v, key=lambda t: t[0])] for p, v in sorted(runs.items())}


def window_mean_and_drift(g, y, start):
    k = g >= start - 1e-12
    slope = np.polyfit(g[k], y[k], 1)[0]
    return y[k].mean(), slope * (g[k][-1] - g[k][0])


def steady(samples, keys=("phi", "sigma", "mu")):
    """Averaged steady state of one control value: means and drifts of the averaged curves over
    the last WINDOW of the common steps, sems over the samples' own window means."""
    n = min(len(s["gamma"]) for s in samples)
    g = samples[0]["gamma"][:n]
    start = g[-1] - WINDOW
    out = {"samples": len(samples), "gamma_end": g[-1], "complete": start >= g[0] - 1e-12}
    for key in keys:
        curves = np.array([s[key][:n] for s in samples])
        mean, drift = window_mean_and_drift(g, curves.mean(axis=0), start)
        per, drifts = np.array([window_mean_and_drift(g, c, start) for c in curves]).T
        out[key] = mean
        out[key + "_drift"] = drift  # = the mean of the samples' drifts (a linear fit is linear in the data)
        out[key + "_drift_sem"] = drifts.std(ddof=1) / np.sqrt(len(drifts)) if len(drifts) > 1 else 0.0
        out[key + "_sem"] = per.std(ddof=1) / np.sqrt(len(per)) if len(per) > 1 else 0.0
        out[key + "_per_sample"] = per
    out["steady"] = out["complete"] and "phi" in keys and abs(out["phi_drift"]) < DRIFT_TOL
    return out


def linear_fit(phi, y):
    """y = y_0 (phi / phi_c - 1) = a phi + b: y_0 = -b, phi_c = -b / a."""
    a, b = np.polyfit(phi, y, 1)
    return -b, -b / a


def local_slope(ps, phis, lo, hi):
    sel = [(p, f) for p, f in zip(ps, phis) if lo * 0.999 <= p <= hi * 1.001]
    if len(sel) < 2:
        return float("nan")
    p, f = np.array(sel).T
    return np.polyfit(f, p, 1)[0]


def declared_range(ps, phis):
    """(P_min, slope low, slope high, agree) for each candidate P_min; the chosen one first."""
    rows = []
    for pmin in ps:
        if pmin * 100 > max(ps) * 1.001:
            break
        s1, s2 = local_slope(ps, phis, pmin, 10 * pmin), local_slope(ps, phis, 10 * pmin, 100 * pmin)
        rows.append((pmin, s1, s2, abs(s1 - s2) <= AGREE * max(abs(s1), abs(s2))))
    chosen = next((r for r in rows if r[3]), rows[0] if rows else None)
    return chosen, rows


def mu_fit(ps, mus):
    best = None
    for beta in np.linspace(0.05, 1.5, 291):
        A = np.vstack([np.ones_like(ps), -ps ** beta]).T
        coef, res, *_ = np.linalg.lstsq(A, mus, rcond=None)
        r = np.sum((A @ coef - mus) ** 2)
        if best is None or r < best[0]:
            best = (r, coef[0], coef[1], beta)
    return best[1], best[2], best[3]


def fits(ps, st, lo, hi):
    sel = [i for i, p in enumerate(ps) if lo * 0.999 <= p <= hi * 1.001]
    phi = np.array([st[i]["phi"] for i in sel])
    P0, phicP = linear_fit(phi, np.array([ps[i] for i in sel]))
    s0, phics = linear_fit(phi, np.array([st[i]["sigma"] for i in sel]))
    mu0, c, beta = mu_fit(np.array(ps), np.array([s["mu"] for s in st]))
    return {"P_0": P0, "phi_c^P": phicP, "sigma_0": s0, "phi_c^sigma": phics, "mu_0": mu0, "c": c, "beta": beta,
            "sigma_0/P_0": s0 / P0, "phi_c^P - phi_c^sigma": phicP - phics,
            "P_Y": P0 * (PHI_J / phicP - 1), "sigma_Y": s0 * (PHI_J / phics - 1)}


def bootstrap(st, ps, lo, hi, rng):
    """The window mean of the averaged curve is the mean of the samples' window means (every
    sample has the same steps), so a redraw of samples only re-averages those."""
    draws = []
    for _ in range(BOOT):
        redrawn = []
        for s in st:
            pick = rng.integers(0, s["samples"], s["samples"])
            redrawn.append({key: s[key + "_per_sample"][pick].mean() for key in ("phi", "sigma", "mu")})
        draws.append(fits(ps, redrawn, lo, hi))
    return {k: np.std([d[k] for d in draws], ddof=1) for k in draws[0]}


def plot(ps, st, runs, f, prefix):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for p in ps:
        n = min(len(s["gamma"]) for s in runs[p])
        ax[0].plot(runs[p][0]["gamma"][:n], np.mean([s["phi"][:n] for s in runs[p]], axis=0), lw=1, label=f"P = {p:g}")
    ax[0].set_xlabel("gamma"); ax[0].set_ylabel("<phi>"); ax[0].legend(fontsize=7)
    ax[0].set_title("sample-averaged density under shear")
    phi = np.array([s["phi"] for s in st]); ephi = np.array([s["phi_sem"] for s in st])
    ax[1].errorbar(phi, ps, xerr=ephi, fmt="o", label="P_s")
    ax[1].errorbar(phi, [s["sigma"] for s in st], xerr=ephi, yerr=[s["sigma_sem"] for s in st], fmt="s", label="sigma_s")
    x = np.linspace(min(f["phi_c^P"], f["phi_c^sigma"]), phi.max(), 50)
    ax[1].plot(x, f["P_0"] * (x / f["phi_c^P"] - 1), "C0-", lw=0.8)
    ax[1].plot(x, f["sigma_0"] * (x / f["phi_c^sigma"] - 1), "C1-", lw=0.8)
    ax[1].set_xlabel("phi_s"); ax[1].set_yscale("log"); ax[1].legend(fontsize=7); ax[1].set_title("steady-state EOS (Fig. 3a, S9)")
    mus = np.array([s["mu"] for s in st])
    ax[2].errorbar(ps, mus, yerr=[s["mu_sem"] for s in st], fmt="o")
    pp = np.logspace(np.log10(min(ps)), np.log10(max(ps)), 50)
    ax[2].plot(pp, f["mu_0"] - f["c"] * pp ** f["beta"], "k--", lw=0.8)
    ax[2].set_xscale("log"); ax[2].set_xlabel("P_s"); ax[2].set_ylabel("mu_s"); ax[2].set_title("mu_s = mu_0 - c P^beta (S4)")
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=110)


def main():
    folder = sys.argv[1]
    prefix = sys.argv[2] if len(sys.argv) > 2 else None
    runs = load(folder)
    ps = [p for p in runs if len(runs[p]) >= 2]
    st = [steady(runs[p]) for p in ps]
    print("| P | samples | gamma_end | <phi>_s | drift of <phi> (last 0.2) +- its sem | steady (SI: < 2e-4) | drift within 2 sem | sigma_s | mu_s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for p, s in zip(ps, st):
        flat = abs(s["phi_drift"]) <= 2 * s["phi_drift_sem"]
        print(f"| {p:g} | {s['samples']} | {s['gamma_end']:.3g} | {s['phi']:.5f} +- {s['phi_sem']:.5f} | "
              f"{s['phi_drift']:+.1e} +- {s['phi_drift_sem']:.1e} | {'yes' if s['steady'] else 'no'} | {'yes' if flat else 'no'} | "
              f"{s['sigma']:.3e} +- {s['sigma_sem']:.1e} | {s['mu']:.4f} +- {s['mu_sem']:.4f} |")
    chosen, rows = declared_range(ps, [s["phi"] for s in st])
    if chosen is None:
        print("\nfewer than two decades of pressure: no fit range can be declared, no fits")
        return
    print("\nFit range: local slopes dP_s/dphi_s")
    for pmin, s1, s2, ok in rows:
        print(f"  P_min = {pmin:g}: over [{pmin:g}, {10 * pmin:g}] {s1:.4f}, over [{10 * pmin:g}, {100 * pmin:g}] {s2:.4f}: "
              f"{'agree within' if ok else 'differ by more than'} {AGREE:.0%}")
    lo, hi = chosen[0], 100 * chosen[0]
    print(f"declared range: P in [{lo:g}, {hi:g}]{'' if chosen[3] else ' (NO candidate agreed: the lowest is used and the fit is not linear-regime)'}")
    f = fits(ps, st, lo, hi)
    err = bootstrap(st, ps, lo, hi, np.random.default_rng(1))
    print(f"\n| quantity | ours (epsilon / D_small^3) | bootstrap error | ours x {UNIT:g} (epsilon / <D>^3) | paper (BD) |")
    print("| --- | --- | --- | --- | --- |")
    for k in ("P_0", "phi_c^P", "sigma_0", "phi_c^sigma", "phi_c^P - phi_c^sigma", "sigma_0/P_0", "mu_0", "beta", "P_Y", "sigma_Y"):
        scaled = f"{f[k] * UNIT:.4g} +- {err[k] * UNIT:.2g}" if k in PRESSURES else "(unit-free)"
        print(f"| {k} | {f[k]:.5g} | {err[k]:.2g} | {scaled} | {PAPER.get(k, '-')} |")
    if prefix:
        with open(prefix + ".csv", "w") as out:
            out.write("P,samples,phi_s,phi_s_sem,phi_drift,steady,sigma_s,sigma_s_sem,mu_s,mu_s_sem\n")
            for p, s in zip(ps, st):
                out.write(f"{p:g},{s['samples']},{s['phi']:.8g},{s['phi_sem']:.3g},{s['phi_drift']:.3g},{int(s['steady'])},"
                          f"{s['sigma']:.8g},{s['sigma_sem']:.3g},{s['mu']:.8g},{s['mu_sem']:.3g}\n")
        plot(ps, st, runs, f, prefix)


if __name__ == "__main__":
    main()
