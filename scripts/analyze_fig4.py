#!/usr/bin/python3
"""Main Fig. 4 (the generalized jamming phase diagram) and SI Figs. S1, S6, S8, S11 from
constant-volume shear of packings jammed at phi_j, run on both sides of phi_j
(scripts/reproduce/rescale_scan.sh).

usage: analyze_fig4.py SCAN_DIR PREP_DIR EOS_DIR OUT_PREFIX     (markdown on stdout)

SCAN_DIR: cv_<stem>_phi<PHI>_s<seed>.{csv,txt}, one run per packing and phi.
PREP_DIR: the packings' jamming summaries (<stem>_s<seed>.txt of jam_scan.sh: phi_J_mean).
EOS_DIR:  iso_s<seed>.csv, the isotropic compression of each packing from its phi_j
          (jampack-jam --input PACKING --eos-to PHI --csv), the paper's P_iso(phi).
Per phi, over the samples (sample-averaged curves, as the SI):
  start: jammed (IJ) when the relaxed start has E/N > 1e-16 (the SI's criterion), else unjammed (SJ: shear-jams at gamma_j,
  the first strain with sigma_xz above the run's --stress-threshold; UJ: never jams in the run);
  P_Y = P_s and sigma_Y = sigma_s: the averaged curves' means over the last WINDOW = 0.2 of
  strain, sems from the samples' own window means, and the fitted drift across the window;
  sigma_Y' (SI Fig. S11): the peak of sigma_xz(gamma), mean over samples.
Writes OUT_PREFIX.csv (one row per phi), OUT_PREFIX.png (Fig. 4a-b: P_Y, sigma_Y and P_iso
against phi), OUT_PREFIX_s1.png (P and E/N against gamma below phi_j, SI Fig. S1),
OUT_PREFIX_s6_s8.png (P and mu against gamma above phi_j, SI Figs. S6, S8), OUT_PREFIX_s11.png,
OUT_PREFIX_fig1d.png (E/N against Z_NR under shear jamming and isotropic compression, main Fig. 1d),
OUT_PREFIX_s3.png (mu against gamma - gamma_j for the runs that shear-jam, SI Fig. S3b).
Uses Debian's numpy and matplotlib (/usr/bin/python3).
"""
import csv
import glob
import os
import re
import sys

import numpy as np
from analyze_table_s1 import steady
from jampack_summary import summary

# the paper's PD steady-state EOS (Table S1): P_s = P_0 (phi / phi_c - 1), sigma_s = sigma_0 (phi / phi_c - 1)
PAPER_PD = {"P_0": 0.217, "phi_c^P": 0.656, "sigma_0": 0.021, "phi_c^sigma": 0.656, "P_0'": 0.21}


def paper_eos(phi, which):
    """The paper's PD steady state at phi: which = "P" or "sigma"."""
    return PAPER_PD[which + "_0"] * (phi / PAPER_PD["phi_c^" + which] - 1)
JAMMED_ENERGY = 1e-16  # the SI's criterion: a relaxed start with E/N above this is jammed


def sem(v):
    v = np.asarray(v, dtype=float)
    return v.std(ddof=1) / np.sqrt(len(v)) if len(v) > 1 else float("nan")


def load_runs(folder):
    """{phi: [run]}; run: the CSV's columns (step 0, the relaxed start, kept) and its summary."""
    runs = {}
    for path in sorted(glob.glob(os.path.join(folder, "cv_*_phi*_s*.csv"))):
        m = re.search(r"_phi([0-9.]+)_s(\d+)\.csv$", path)
        txt = path[:-4] + ".txt"
        if not m or not os.path.exists(txt):
            continue
        s = summary(txt)
        if s.get("status") != "converged":
            print(f"warning: {txt} ended {s.get('status')}; left out", file=sys.stderr)
            continue
        d = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
        runs.setdefault(float(m.group(1)), []).append({"seed": int(m.group(2)), "csv": d, "summary": s})
    return dict(sorted(runs.items()))


def phi_j_of(prep):
    """{seed: phi_j} from the packings' jamming summaries."""
    out = {}
    for path in glob.glob(os.path.join(prep, "*_s*.txt")):
        m = re.search(r"_s(\d+)\.txt$", path)
        s = summary(path)
        if m and "phi_J_mean" in s:
            out[int(m.group(1))] = float(s["phi_J_mean"])
    return out


def averaged(runs, column):
    """The step-by-step mean over samples of one column (steps after the start), and its strains."""
    n = min(len(r["csv"]) for r in runs)
    g = runs[0]["csv"]["gamma"][1:n]
    return g, np.array([r["csv"][column][1:n] for r in runs])


def row_of(phi, runs):
    p0 = [float(r["csv"]["pressure"][0]) for r in runs]
    jammed = [float(r["csv"]["energy_per_particle"][0]) > JAMMED_ENERGY for r in runs]
    if any(jammed) != all(jammed):
        print(f"warning: at phi = {phi} some starts are jammed and some not", file=sys.stderr)
    gj = [float(r["summary"]["gamma_j"]) for r in runs if "gamma_j" in r["summary"]]
    start = "IJ" if all(jammed) else "mixed" if any(jammed) else "SJ" if len(gj) == len(runs) else "UJ" if not gj else "mixed"
    row = {"phi": phi, "samples": len(runs), "start": start, "P_init": np.mean(p0), "P_init_sem": sem(p0)}
    row["gamma_j"], row["gamma_j_sem"] = (np.mean(gj), sem(gj)) if gj and not any(jammed) else (float("nan"), float("nan"))
    columns = {"P_Y": "pressure", "sigma_Y": "shear_stress", "mu_s": "mu"}
    st = steady([{"gamma": r["csv"]["gamma"][1:], **{k: r["csv"][c][1:] for k, c in columns.items()}} for r in runs],
                keys=tuple(columns))  # the Table S1 analysis' averaged steady state (last 0.2)
    for key in columns:
        row[key], row[key + "_sem"], row[key + "_drift"] = st[key], st[key + "_sem"], st[key + "_drift"]
    row["gamma_end"] = float(st["gamma_end"])
    peaks = [float(r["summary"]["stress_peak"]) for r in runs]
    row["sigma_Y_peak"], row["sigma_Y_peak_sem"] = np.mean(peaks), sem(peaks)
    return row


def load_eos(folder):
    """[(seed, phi, P, phi / phi_J - 1, Z_NR, E/N)] of the isotropic compressions."""
    out = []
    for path in sorted(glob.glob(os.path.join(folder, "iso_s*.csv"))):
        seed = int(re.search(r"iso_s(\d+)\.csv$", path).group(1))
        with open(path) as f:
            rows = [r for r in csv.DictReader(f) if r["status"] == "converged"]
        out.append((seed, *(np.array([float(r[c]) for r in rows]) for c in ("phi", "pressure", "phi_over_phi_J_minus_1", "Z_NR", "energy_per_particle"))))
    return out


def fmt(v, e):
    return f"{v:.4g} +- {e:.1g}" if np.isfinite(e) else f"{v:.4g}"


def branch_at(rows, kind, key, phi_j):
    """Linear fit of one branch (IJ or SJ) of key against phi, evaluated at phi_j."""
    sel = [(r["phi"], r[key]) for r in rows if r["start"] == kind]
    if len(sel) < 2:
        return float("nan")
    f, y = np.array(sel).T
    a, b = np.polyfit(f, y, 1)
    return a * phi_j + b


def fits(rows, eos, phi_j):
    """Table S1's PD row from these runs (the paper: constant volume gives the constant-pressure
    fits): P_s = P_0 (phi / phi_c^P - 1) and sigma_s = sigma_0 (phi / phi_c^sigma - 1) by least
    squares over every phi that jammed (IJ and SJ); P_iso = P_0' (phi / phi_j - 1) over each
    isotropic compression (its own phi_j), mean over packings."""
    jammed = [r for r in rows if r["start"] in ("IJ", "SJ")]
    paper = PAPER_PD
    print("\n| Table S1, PD | ours | paper | from |")
    print("| --- | --- | --- | --- |")
    if len(jammed) >= 2:
        f = np.array([r["phi"] for r in jammed])
        for name, key in (("P", "P_Y"), ("sigma", "sigma_Y")):
            a, b = np.polyfit(f, [r[key] for r in jammed], 1)
            src = f"{len(jammed)} packing fractions {f.min():.3f}-{f.max():.3f}, constant volume"
            print(f"| {name}_0 | {-b:.4g} | {paper[name + '_0']} | {src} |")
            print(f"| phi_c^{name} | {-b / a:.4f} | {paper['phi_c^' + name]} | {src} |")
    slopes = []
    for seed, f, p, x, _, _ in eos:  # x = phi / phi_J - 1, phi_J that compression's own (its packing's phi_j)
        if len(x) >= 2:
            slopes.append(np.sum(x * p) / np.sum(x * x))  # P_iso = P_0' x, through the origin
    if slopes:
        p0 = paper["P_0'"]
        print(f"| P_0' | {fmt(np.mean(slopes), sem(slopes))} | {p0} | "
              f"isotropic compression of {len(slopes)} packings from phi_j |")


def energy_against_contacts(rows, runs, eos):
    """Main Fig. 1d: E/N against Z_NR, under shear (every jammed step of the runs that shear-jam)
    and under isotropic compression. Prints the shear steps' log10 (E/N) less the compression's at
    the same Z_NR (interpolated in log E, inside the compression's range of Z_NR): zero where E/N
    is one function of Z_NR whatever the route."""
    zc = np.concatenate([e[4] for e in eos]) if eos else np.array([])
    ec = np.concatenate([e[5] for e in eos]) if eos else np.array([])
    keep = ec > JAMMED_ENERGY
    zc, lc = zc[keep], np.log10(ec[keep])
    order = np.argsort(zc)
    zc, lc = zc[order], lc[order]
    shear = []
    for r in rows:
        if r["start"] != "SJ":
            continue
        for run in runs[r["phi"]]:
            d = run["csv"]
            k = (d["step"] > 0) & (d["energy_per_particle"] > JAMMED_ENERGY)
            shear += list(zip(d["Z_NR"][k], d["energy_per_particle"][k]))
    if not shear or len(zc) < 2:
        return zc, lc, np.array(shear)
    z, e = np.array(shear).T
    inside = (z >= zc[0]) & (z <= zc[-1])
    d = np.log10(e[inside]) - np.interp(z[inside], zc, lc)
    if len(d):
        q = np.percentile(d, [10, 50, 90])
        print(f"\nFig. 1d: {inside.sum()} of {len(z)} jammed shear steps lie in the compression's Z_NR range "
              f"{zc[0]:.2f}-{zc[-1]:.2f}; log10 E/N under shear less under compression at the same Z_NR: "
              f"median {q[1]:+.3f}, 10-90% {q[0]:+.3f} to {q[2]:+.3f}")
    return zc, lc, np.array(shear)


OFFSETS = (0.005, 0.02, 0.05, 0.1, 0.3, 1.0)


def friction_after_jamming(rows, runs):
    """SI Fig. S3b: mu = sigma_xz / P against gamma - gamma_j for the runs that shear-jam; prints
    the sample mean of mu at a few offsets. [(phi, [(gamma - gamma_j, mu) per sample])]."""
    out = []
    for r in rows:
        if r["start"] != "SJ":
            continue
        per = []
        for run in runs[r["phi"]]:
            d, gj = run["csv"], float(run["summary"]["gamma_j"])
            k = (d["step"] > 0) & (d["gamma"] >= gj - 1e-12)
            per.append((d["gamma"][k] - gj, d["mu"][k]))
        out.append((r["phi"], per))
    if out:
        print("\n| phi (SI Fig. S3b) | " + " | ".join(f"mu at gamma - gamma_j = {o}" for o in OFFSETS) + " |")
        print("| --- |" + " --- |" * len(OFFSETS))
        for phi, per in out:
            cells = []
            for o in OFFSETS:
                v = [m[np.argmin(abs(x - o))] for x, m in per if len(x) and x[-1] >= o - 1e-9]
                cells.append(fmt(np.mean(v), sem(v)) if v else "-")
            print(f"| {phi:.3f} | " + " | ".join(cells) + " |")
    return out


def plots(prefix, rows, runs, eos, phi_j):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colour = {"IJ": "tab:red", "SJ": "tab:blue", "UJ": "tab:gray", "mixed": "tab:gray"}
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for panel, key, label in ((0, "P_Y", "$P_Y = P_s$"), (1, "sigma_Y", r"$\sigma_Y = \sigma_{xz,s}$")):
        for r in rows:
            ax[panel].errorbar(r["phi"], r[key], yerr=r[key + "_sem"], fmt="o", color=colour[r["start"]])
        ax[panel].axvline(phi_j, ls=":", color="k")
        f = np.linspace(min(r["phi"] for r in rows), max(r["phi"] for r in rows), 50)
        ax[panel].plot(f, paper_eos(f, "P" if key == "P_Y" else "sigma"), "--", color="gray", lw=1,
                       label="paper's PD steady-state fit (Table S1)")
        ax[panel].set_xlabel(r"$\phi$")
        ax[panel].set_ylabel(label)
    for k, (seed, f, p, *_) in enumerate(eos):
        ax[0].plot(f, p, "-", color="tab:red", lw=1, label=r"$P_{iso}$ from $\phi_j$" if k == 0 else None)
    if eos:
        ax[1].plot([phi_j, max(e[1].max() for e in eos)], [0, 0], "-", color="tab:red", lw=2,
                   label=r"isotropic compression from $\phi_j$ ($\sigma_{xz}$ = 0)")
        ax[1].legend(fontsize=8)
    for a in ax:
        a.set_ylim(bottom=-0.03 * a.get_ylim()[1])
    ax[0].plot([], [], "o", color="tab:red", label=r"IJ ($\phi > \phi_j$)")
    ax[0].plot([], [], "o", color="tab:blue", label=r"SJ ($\phi < \phi_j$)")
    ax[0].legend(fontsize=8)
    fig.suptitle(rf"PD, constant-volume AQS, $\phi_j$ = {phi_j:.4f} (dotted)")
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=120)

    def curves(name, kinds, columns, ylabels, logy):
        fig, ax = plt.subplots(1, len(columns), figsize=(5 * len(columns), 4))
        for phi, rs in runs.items():
            r = next(x for x in rows if x["phi"] == phi)
            if r["start"] not in kinds:
                continue
            for panel, column in enumerate(columns):
                g, c = averaged(rs, column)
                y = c.mean(axis=0)
                ax[panel].plot(g, y if not logy[panel] else np.where(y > 0, y, np.nan), label=rf"$\phi$ = {phi:.3f}")
        for panel, yl in enumerate(ylabels):
            ax[panel].set_xlabel(r"$\gamma$")
            ax[panel].set_ylabel(yl)
            if logy[panel]:
                ax[panel].set_yscale("log")
        if ax[0].get_lines():
            ax[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(f"{prefix}_{name}.png", dpi=120)

    curves("s1", ("SJ",), ("pressure", "energy_per_particle"), ("<P>", "<E/N>"), (True, True))
    curves("s6_s8", ("IJ",), ("pressure", "mu"), ("<P>", r"<$\mu$>"), (False, False))
    s3 = friction_after_jamming(rows, runs)
    if s3:
        fig, ax = plt.subplots(figsize=(5, 4))
        for phi, per in s3:
            n = min(len(x) for x, _ in per)
            ax.semilogx(per[0][0][1:n], np.mean([m[1:n] for _, m in per], axis=0), label=rf"$\phi$ = {phi:.3f}")
        ax.set_xlabel(r"$\gamma - \gamma_j$")
        ax.set_ylabel(r"$\mu = \sigma_{xz} / P$ (sample mean)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(prefix + "_s3.png", dpi=120)
    zc, lc, shear = energy_against_contacts(rows, runs, eos)
    fig, ax = plt.subplots(figsize=(5, 4))
    if len(shear):
        ax.semilogy(shear[:, 0], shear[:, 1], ".", ms=2, color="tab:blue", label="shear jamming (every jammed step)")
    if len(zc):
        ax.semilogy(zc, 10**lc, "-", color="tab:red", label="isotropic compression")
    ax.set_xlabel(r"$Z_{NR}$")
    ax.set_ylabel("E/N")
    if ax.get_lines():
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + "_fig1d.png", dpi=120)
    fig, ax = plt.subplots(figsize=(5, 4))
    for r in rows:
        ax.errorbar(r["phi"], r["sigma_Y_peak"], yerr=r["sigma_Y_peak_sem"], fmt="s", color=colour[r["start"]])
    ax.axvline(phi_j, ls=":", color="k")
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel(r"$\sigma_Y'$ (peak of $\sigma_{xz}$)")
    fig.tight_layout()
    fig.savefig(prefix + "_s11.png", dpi=120)


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    scan, prep, eos_dir, prefix = sys.argv[1:]
    runs = load_runs(scan)
    if not runs:
        sys.exit(f"analyze_fig4.py: no finished run in {scan}")
    pj = phi_j_of(prep)
    seeds = sorted({r["seed"] for rs in runs.values() for r in rs})
    missing = [s for s in seeds if s not in pj]
    if missing:
        sys.exit(f"analyze_fig4.py: no phi_J_mean in {prep} for seeds {missing}")
    phi_j = np.mean([pj[s] for s in seeds])
    print(f"phi_j of the packings: {fmt(phi_j, sem([pj[s] for s in seeds]))} (seeds " +
          ", ".join(f"{s}: {pj[s]:.5f}" for s in seeds) + ")\n")
    rows = [row_of(phi, rs) for phi, rs in runs.items()]
    eos = load_eos(eos_dir)
    print("| phi | samples | start | P_init | gamma_j | P_Y = P_s | drift of <P> | paper's P_s | sigma_Y = sigma_s | paper's sigma_s | "
          "mu_s | sigma_Y' (peak) | strain |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['phi']:.3f} | {r['samples']} | {r['start']} | {fmt(r['P_init'], r['P_init_sem'])} | "
              f"{fmt(r['gamma_j'], r['gamma_j_sem']) if np.isfinite(r['gamma_j']) else '-'} | {fmt(r['P_Y'], r['P_Y_sem'])} | "
              f"{r['P_Y_drift']:+.1e} | {paper_eos(r['phi'], 'P'):.4g} | {fmt(r['sigma_Y'], r['sigma_Y_sem'])} | "
              f"{paper_eos(r['phi'], 'sigma'):.4g} | {fmt(r['mu_s'], r['mu_s_sem'])} | "
              f"{fmt(r['sigma_Y_peak'], r['sigma_Y_peak_sem'])} | {r['gamma_end']:.2f} |")
    print("\n(paper's P_s, sigma_s: its PD fits of Table S1 evaluated at phi, P_0 = 0.217, sigma_0 = 0.021, phi_c = 0.656)\n")
    for key, which in (("P_Y", "P"), ("sigma_Y", "sigma")):
        ij, sj = branch_at(rows, "IJ", key, phi_j), branch_at(rows, "SJ", key, phi_j)
        print(f"{key} at phi_j = {phi_j:.4f} from a line through each branch: IJ {ij:.4g}, SJ {sj:.4g}; "
              f"the paper's fits there {paper_eos(phi_j, which):.4g}; isotropic compression: 0")
    for seed, f, p, *_ in eos:
        above = [(r["phi"], r["P_init"]) for r in rows if r["start"] == "IJ" and f.min() <= r["phi"] <= f.max()]
        if above:
            print(f"P_iso of packing {seed} (compression in small steps) against the affine jump of the scan's starts: " +
                  ", ".join(f"phi {phi:.3f}: {np.interp(phi, f, p):.4g} vs {p0:.4g}" for phi, p0 in above))
    fits(rows, eos, phi_j)
    with open(prefix + ".csv", "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    plots(prefix, rows, runs, eos, phi_j)


if __name__ == "__main__":
    main()
