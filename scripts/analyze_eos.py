#!/usr/bin/python3
"""Fit of the isotropic equation of state P_iso = P_0' (phi / phi_J - 1) (paper Fig. 3a).

usage: analyze_eos.py [--scale S] [--xmax X] [--summary out.csv] eos.csv ...

Each CSV is written by `jampack-jam --eos-to phi --csv eos.csv` (columns sample, phi,
phi_over_phi_J_minus_1, pressure, ...). The fit is least squares through the origin over
0 < phi/phi_J - 1 <= X (default 0.05); S multiplies the pressures first (1.728 turns a BD
pressure in epsilon / D_small^3 into the paper's epsilon / <D>^3). Prints one line per file,
the fit over all of them, and the mean of the per-sample P_0' with its standard error; with
--summary, one CSV row per file (phi_J, P_0', residual, Z_NR) for committing next to the docs. Uses Debian's numpy (/usr/bin/python3).
"""
import sys

import numpy as np


def main(argv):
    scale, xmax, files, summary = 1.0, 0.05, [], None
    it = iter(argv)
    for a in it:
        if a == "--scale":
            scale = float(next(it))
        elif a == "--xmax":
            xmax = float(next(it))
        elif a == "--summary":
            summary = next(it)
        else:
            files.append(a)
    xs, ps, rows = [], [], []
    for f in files:
        d = np.genfromtxt(f, delimiter=",", names=True, dtype=None, encoding=None)
        x, p = d["phi_over_phi_J_minus_1"], d["pressure"] * scale
        keep = (x > 0) & (x <= xmax) & (d["status"] == "converged")
        slope = np.sum(x[keep] * p[keep]) / np.sum(x[keep] ** 2)
        rel = np.sqrt(np.mean((p[keep] - slope * x[keep]) ** 2)) / np.mean(p[keep])
        print(f"{f}: {keep.sum()} points, P_0' = {slope:.4f} (rms residual / mean P {rel:.2f}), "
              f"Z_NR at the last point {d['Z_NR'][keep][-1]:.3f}, not converged {np.sum(d['status'] != 'converged')}")
        xs.append(x[keep])
        ps.append(p[keep])
        phi_j = float(np.median(d["phi"][keep] / (1 + x[keep])))
        rows.append((f.split("/")[-1], phi_j, slope, rel, d["Z_NR"][keep][-1], int(keep.sum())))
    x, p = np.concatenate(xs), np.concatenate(ps)
    print(f"all: P_0' = {np.sum(x * p) / np.sum(x * x):.4f} over {len(x)} points, 0 < phi/phi_J - 1 <= {xmax}")
    v = np.array([r[2] for r in rows])
    if len(v) > 1:
        print(f"per-sample mean: P_0' = {v.mean():.4f} +- {v.std(ddof=1) / np.sqrt(len(v)):.4f} (standard error, {len(v)} samples)")
    if summary:
        with open(summary, "w") as out:
            out.write(f"# scripts/analyze_eos.py --scale {scale} --xmax {xmax}\nfile,phi_J,P0_prime,rms_over_mean,Z_NR_last,points\n")
            for r in rows:
                out.write(f"{r[0]},{r[1]:.12f},{r[2]:.6f},{r[3]:.4f},{r[4]:.4f},{r[5]}\n")


if __name__ == "__main__":
    main(sys.argv[1:])
