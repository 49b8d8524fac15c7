#!/usr/bin/env python3
"""Tables of scripts/jamming_routes.sh: phi_J and force evaluations of each route per seed,
the paired differences from the SI's search on the same start, and the cost ratios.

    /usr/bin/python3 scripts/analyze_jamming_routes.py DIR [--csv OUT.csv]

Markdown on stdout. A route's paired difference is compared with that of `skin` (the reference
itself with its forces summed in another order): a cheaper route cannot be held closer to one
trajectory of the reference than the reference is to itself.
"""
import argparse
import glob
import math
import os
import re

ROUTES = [("ref", "SI search (compress 1e-5, decompress 1e-6)"),
          ("skin", "SI search, skin 0.12 (rounding only)"),
          ("f5", "decompression extrapolated (fraction 0.5)"),
          ("f25", "decompression extrapolated (fraction 0.25)"),
          ("f5c4", "decompression extrapolated, compression 1e-4")]


def summary(path):
    out = {}
    for line in open(path):
        if ":" in line:
            k, v = line.split(":", 1)
            out[k.strip()] = v.strip()
    return out


def mean_sem(v):
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, float("nan")
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
    return m, s / math.sqrt(len(v))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--csv")
    a = ap.parse_args()
    runs = {}
    for f in glob.glob(os.path.join(a.dir, "*_s*.txt")):
        m = re.match(r"(\w+?)_N(\d+)_s(\d+)\.txt$", os.path.basename(f))
        if not m:
            continue
        s = summary(f)
        if s.get("status") != "converged":
            print(f"{f}: status {s.get('status', 'missing')}, left out")
            continue
        runs[(m.group(1), int(m.group(3)))] = (float(s["phi_J"]), int(s["force_evals"]), int(s["minimizations"]))
    seeds = sorted({k for (r, k) in runs if r == "ref" and all((q, k) in runs for q, _ in ROUTES)})
    if not seeds:
        raise SystemExit(f"{a.dir}: no seed with every route converged")
    print(f"Seeds with every route converged: {seeds}\n")
    print("| seed | SI phi_J | SI evaluations | " + " | ".join(f"{r}: phi_J - SI | {r}: SI evals / evals" for r, _ in ROUTES[1:]) + " |")
    print("| --- | --- | --- | " + " | ".join("--- | ---" for _ in ROUTES[1:]) + " |")
    rows = []
    for k in seeds:
        phi0, ev0, _ = runs[("ref", k)]
        cells = []
        for r, _ in ROUTES[1:]:
            phi, ev, mins = runs[(r, k)]
            cells += [f"{phi - phi0:+.6f}", f"{ev0 / ev:.2f}"]
            rows.append((k, r, phi, ev, mins, phi - phi0, ev0 / ev))
        rows.append((k, "ref", phi0, ev0, runs[("ref", k)][2], 0.0, 1.0))
        print(f"| {k} | {phi0:.6f} | {ev0:,} | " + " | ".join(cells) + " |")
    print("\n| route | phi_J mean +- sem | paired difference from SI: mean +- sem | rms | total SI evals / total evals | minimizations (mean) |")
    print("| --- | --- | --- | --- | --- | --- |")
    ev_ref = sum(runs[("ref", k)][1] for k in seeds)
    for r, what in ROUTES:
        phis = [runs[(r, k)][0] for k in seeds]
        d = [runs[(r, k)][0] - runs[("ref", k)][0] for k in seeds]
        m, s = mean_sem(phis)
        dm, ds = mean_sem(d)
        rms = math.sqrt(sum(x * x for x in d) / len(d))
        ev = sum(runs[(r, k)][1] for k in seeds)
        mins = sum(runs[(r, k)][2] for k in seeds) / len(seeds)
        print(f"| {r}: {what} | {m:.5f} +- {s:.5f} | {dm:+.5f} +- {ds:.5f} | {rms:.5f} | {ev_ref / ev:.2f} | {mins:.0f} |")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("seed,route,phi_J,force_evals,minimizations,phi_J_minus_si,si_evals_over_evals\n")
            for row in sorted(rows):
                f.write("%d,%s,%.12f,%d,%d,%.3e,%.4f\n" % row)


if __name__ == "__main__":
    main()
