#!/usr/bin/python3
"""phi_J from thermal hard-sphere starts (issue 10) from `scripts/reproduce/jam_scan.sh`: one row
per control value (the LS rate g of --prepare thermal, phi_g of --prepare swap, or one row for
--prepare random), with the sample mean and standard error of phi_J, the hard-sphere state the
search started from (its phi and beta P / rho) and what every run ended with. A run that did not
end `converged` is listed and left out of the means, never hidden.

usage: analyze_jam_scan.py OUTDIR [summary.csv [STEM.png]]     (markdown on stdout; STEM_<prepare>.png for
every preparation scanned over two values or more: phi_J against the control value, sample means
with their standard errors and every sample)
"""
import glob
import math
import os
import re
import sys


def summary(path):
    out = {}
    with open(path) as f:
        for line in f:
            key, sep, value = line.rstrip("\n").partition(": ")
            if sep:
                out[key] = value
    return out


def bmcsl_pd(phi):
    """BMCSL beta P / rho of the paper's PD model, P(D) ~ D^-3 on [0.725, 0.725 / 0.45], from the
    distribution's exact moments (a finite sample's moments differ by < 1%): the equilibrium
    fluid's pressure that a swap-equilibrated state at phi_g should show."""
    a = 0.725
    b = a / 0.45
    c = 2 / (a ** -2 - b ** -2)
    m1, m2, m3 = c * (1 / a - 1 / b), c * math.log(b / a), c * (b - a)
    x0 = 6 * phi / (math.pi * m3) * math.pi / 6
    x1, x2, x3 = x0 * m1, x0 * m2, phi
    return 1 / (1 - x3) + 3 * x1 * x2 / (x0 * (1 - x3) ** 2) + x2 ** 3 * (3 - x3) / (x0 * (1 - x3) ** 3)


def mean_sem(values):
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1) / n)


def main():
    pattern = re.compile(r"(thermal|swap|random)_([a-z]+)_N(\d+)_(?:g([^_]+)_|phig([^_]+)_)?s(\d+)\.txt$")
    rows = {}
    for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.txt"))):
        m = pattern.search(os.path.basename(path))
        if not m:
            continue
        prepare, sizes, n, g, phig, seed = m.groups()
        value = g or phig or "-"
        rows.setdefault((prepare, sizes, int(n), value), []).append((int(seed), summary(path)))
    if not rows:
        sys.exit(f"analyze_jam_scan.py: no run summaries in {sys.argv[1]}")
    control = {"thermal": "g (LS rate)", "swap": "phi_g", "random": "-"}
    print(f"| prepare | sizes | N | {' / '.join(sorted({control[k[0]] for k in rows}))} | samples (converged) | phi_J mean +- sem | "
          "phi_J per seed | hs phi mean | hs beta P / rho mean | BMCSL (PD swap) | hs stationary | wall s (mean, loaded machine) | not converged |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    points = []
    csv = ["prepare,sizes,N,value,seed,status,phi_J,hs_phi,hs_beta_p_over_rho,hs_stationary,wall_s"]
    key_order = sorted(rows, key=lambda k: (k[0], k[1], k[2], float(k[3]) if k[3] != "-" else 0))
    for key in key_order:
        prepare, sizes, n, value = key
        runs = sorted(rows[key])
        ok = [s for _, s in runs if s.get("status") == "converged"]
        bad = [f"seed {seed}: {s.get('status', 'no status')} ({s.get('sample_0_hs_status', '')})" for seed, s in runs
               if s.get("status") != "converged"]
        phis = [float(s["phi_J_mean"]) for s in ok]
        m, e = mean_sem(phis)
        hs_phi = mean_sem([float(s["hs_phi_mean"]) for s in ok if "hs_phi_mean" in s])[0]
        hs_z = mean_sem([float(s["hs_beta_p_over_rho_mean"]) for s in ok if "hs_beta_p_over_rho_mean" in s])[0]
        wall = mean_sem([float(s["wall_s"]) for _, s in runs if "wall_s" in s])[0]
        per_seed = ", ".join(f"{seed}: {float(s['phi_J_mean']):.4f}" for seed, s in runs if s.get("status") == "converged")
        bm = f"{bmcsl_pd(float(value)):.2f}" if prepare == "swap" and sizes == "pd" else "-"
        stationary = "/".join(s.get("sample_0_hs_stationary", "-") for _, s in runs)
        mean = f"{m:.4f} (one sample)" if math.isnan(e) else f"{m:.4f} +- {e:.4f}"
        print(f"| {prepare} | {sizes} | {n} | {value} | {len(runs)} ({len(ok)}) | {mean} | {per_seed} | "
              f"{hs_phi:.4f} | {hs_z:.2f} | {bm} | {stationary} | {wall:.0f} | {'; '.join(bad) or '-'} |")
        if value != "-":
            points.append((prepare, float(value), m, e, phis, f"{sizes.upper()}, N = {n}, {len(ok)} samples"))
        for seed, s in runs:
            csv.append(",".join([prepare, sizes, str(n), value, str(seed), s.get("status", ""), s.get("phi_J_mean", ""),
                                 s.get("hs_phi_mean", ""), s.get("hs_beta_p_over_rho_mean", ""),
                                 s.get("sample_0_hs_stationary", ""), s.get("wall_s", "")]))
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as f:
            f.write("\n".join(csv) + "\n")
    if len(sys.argv) > 3:  # one plot per preparation scanned over two values or more: STEM_<prepare>.png
        stem = sys.argv[3][:-4] if sys.argv[3].endswith(".png") else sys.argv[3]
        for prepare in sorted({p[0] for p in points}):
            mine = [p for p in points if p[0] == prepare]
            if len(mine) >= 2:
                plot(mine, f"{stem}_{prepare}.png", control)


def plot(points, path, control):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for x, m, e, phis in [(p[1], p[2], p[3], p[4]) for p in points]:
        ax.plot([x] * len(phis), phis, "o", color="0.7", ms=3)
    xs = [p[1] for p in points]
    ax.errorbar(xs, [p[2] for p in points], yerr=[0 if math.isnan(p[3]) else p[3] for p in points], fmt="s-", color="C0",
                capsize=3, label="sample mean +- sem")
    if points[0][0] == "thermal":
        ax.set_xscale("log")
    if points[0][0] == "thermal":
        ax.axhline(0.648, color="C3", ls="--", lw=1, label="paper: 0.648 (BD)")
    else:
        ax.axhline(0.655, color="C3", ls="--", lw=1, label="paper: 0.655 (PD, phi_g = 0)")
        ax.axhline(0.689, color="C2", ls=":", lw=1, label="paper: 0.689 (PD, Fig. 2d)")
    ax.set_title(f"--prepare {points[0][0]}: " + "; ".join(sorted({p[5] for p in points})), fontsize=9)
    ax.set_xlabel(control[points[0][0]])
    ax.set_ylabel("phi_J")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()
