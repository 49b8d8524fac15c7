#!/usr/bin/python3
"""Tables and plots of error against run time (docs/accuracy.md).

usage: analyze_accuracy.py [out/accuracy] [docs/img]

Reads what scripts/accuracy_shear.sh and scripts/accuracy_jamming.sh wrote and prints markdown:
  (a) trace_<minimizer>_<precision>.csv: max force against wall time of one relaxation; the
      table gives the time to reach 1e-10, 1e-12, 1e-14 and the floor reached;
  (b) shear_<label>.csv: sigma_xz(gamma) on [0, 0.02] against the reference (shear_ref.csv,
      dgamma = 1e-5, max |f| < 1e-14), interpolated linearly at each strain of the run;
  (c) jam_<label>.txt: phi_J per sample against the reference search (jam_ref.txt).
Plots land in <img>/accuracy_relaxation.png and <img>/accuracy_shear.png.
Uses Debian's numpy and matplotlib (/usr/bin/python3).
"""
import glob
import os
import sys

import numpy as np
from jampack_summary import summary


def table(head, rows):
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for r in rows:
        print("| " + " | ".join(str(c) for c in r) + " |")
    print()


def traces(folder, img, plt):
    rows = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for path in sorted(glob.glob(os.path.join(folder, "trace_*.csv"))):
        d = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
        if d.size == 0:
            continue
        name = os.path.basename(path)[6:-4]
        t, f = d["wall_s"], d["max_force"]
        ax.loglog(np.maximum(t, 1e-4), f, lw=1, label=name)
        reach = []
        for tol in (1e-10, 1e-12, 1e-14):
            hit = np.nonzero(f < tol)[0]
            reach.append(f"{t[hit[0]]:.3f} ({hit[0] + 1})" if hit.size else "never")
        s = summary(path[:-4] + ".txt")
        rows.append([name, *reach, f"{f.min():.2g}", len(f), f"{t[-1]:.2f}", s.get("status", "?")])
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("max force component")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(img, "accuracy_relaxation.png"), dpi=120)
    print("(a) one relaxation after a strain step of 1e-4 (N = 2000 BD, phi = 0.66)\n")
    table(["minimizer, scalar", "s (evals) to 1e-10", "to 1e-12", "to 1e-14", "floor", "evals", "wall s", "status"], rows)


def first_drop(g, s, tol=1e-8):
    """Strain of the first plastic event: the first step where sigma_xz falls (the elastic
    branch rises with slope G > 0) by more than tol."""
    drops = np.nonzero(np.diff(s) < -tol)[0]
    return g[drops[0] + 1] if drops.size else float("nan")


def shear(folder, img, plt):
    ref_path = os.path.join(folder, "shear_ref.csv")
    if not os.path.exists(ref_path):
        return
    ref = np.genfromtxt(ref_path, delimiter=",", names=True, dtype=None, encoding=None)
    rg, rs = ref["gamma"], ref["shear_stress"]
    scale = np.sqrt(np.mean(rs**2))
    g1 = first_drop(rg, rs)
    window = (rg >= 0.005)
    ref_mean = np.mean(rs[window])
    rows, pts = [], []
    for path in sorted(glob.glob(os.path.join(folder, "shear_d*.csv"))):
        d = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
        g, s = d["gamma"][1:], d["shear_stress"][1:]
        err = s - np.interp(g, rg, rs)
        rms = np.sqrt(np.mean(err**2)) / scale
        elastic = g < g1
        e_el = np.max(np.abs(err[elastic])) / np.interp(g1, rg, rs) if elastic.any() else float("nan")
        w = g >= 0.005
        e_mean = abs(np.mean(s[w]) - ref_mean) / ref_mean
        summ = summary(path[:-4] + ".txt")
        wall = float(summ.get("wall_s", "nan"))
        name = os.path.basename(path)[6:-4]
        rows.append([name, len(g), summ.get("force_evals", "?"), f"{wall:.1f}", f"{e_el:.1e}", f"{first_drop(d['gamma'], d['shear_stress']):.5f}",
                     f"{e_mean:.2f}", f"{rms:.2f}", summ.get("status", "?")])
        pts.append((wall, e_el, e_mean, name))
    rs_summ = summary(ref_path[:-4] + ".txt")
    print(f"(b) sigma_xz(gamma) on [0, 0.02]; reference dgamma = 1e-5, ftol 1e-14: {rs_summ.get('steps')} steps, "
          f"{rs_summ.get('force_evals')} force evaluations, {float(rs_summ.get('wall_s', 'nan')):.0f} s; first plastic event "
          f"at gamma = {g1:.5f}; mean sigma_xz over [0.005, 0.02] {ref_mean:.3e}, rms {scale:.3e}\n")
    table(["run (dgamma, ftol)", "steps", "force evals", "wall s", "elastic-branch error", "first event at",
           "error of mean sigma [0.005, 0.02]", "rms error / rms sigma", "status"], rows)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for wall, e_el, e_mean, name in pts:
        if np.isfinite(e_el):
            a1.loglog(wall, e_el, "o")
            a1.annotate(name, (wall, e_el), fontsize=6)
        a2.semilogx(wall, e_mean, "o")
        a2.annotate(name, (wall, e_mean), fontsize=6)
    a1.set_xlabel("wall time (s)")
    a1.set_ylabel("elastic branch: max error / sigma at first event")
    a2.set_xlabel("wall time (s)")
    a2.set_ylabel(r"|mean $\sigma_{xz}$ - reference| / reference, $\gamma \in [0.005, 0.02]$")
    fig.tight_layout()
    fig.savefig(os.path.join(img, "accuracy_shear.png"), dpi=120)


def jamming(folder):
    ref_path = os.path.join(folder, "jam_ref.txt")
    if not os.path.exists(ref_path):
        return
    ref = summary(ref_path)
    n = int(ref["samples"])
    phi_ref = np.array([float(ref[f"sample_{k}_phi_J"]) for k in range(n)])
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "jam_*.txt"))):
        s = summary(path)
        if "samples" not in s:
            continue
        phi = np.array([float(s[f"sample_{k}_phi_J"]) for k in range(int(s["samples"]))])
        d = phi - phi_ref[: len(phi)]
        rows.append([os.path.basename(path)[4:-4], f"{np.mean(phi):.6f}", f"{np.mean(d):+.2e}", f"{np.max(np.abs(d)):.2e}",
                     s["force_evals"], f"{float(s['wall_s']):.1f}", s["status"]])
    print(f"(c) phi_J of the same {n} samples (N = 250 BD) against dphi_min = 1e-8, ftol 1e-14, no final cycle\n")
    table(["run", "phi_J mean", "mean error", "max error", "force evals", "wall s", "status"], rows)


def main(folder, img):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(img, exist_ok=True)
    traces(folder, img, plt)
    shear(folder, img, plt)
    jamming(folder)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/accuracy", sys.argv[2] if len(sys.argv) > 2 else "docs/img")
