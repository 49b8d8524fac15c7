#!/usr/bin/python3
"""SI Fig. S2 from `scripts/reproduce.sh s2`: phi_j of mechanically annealed BD packings
against the annealing density phi_a, as sample means with standard errors, and how many cycles
the annealing took (absorbing state: every particle back within 1e-8 after a cycle).

usage: analyze_annealing.py DIR      (reads DIR/anneal_<phi_a>.txt; markdown on stdout)
"""
import glob
import os
import sys

import numpy as np
from jampack_summary import summary

PAPER = {0.650: 0.654, 0.653: 0.656, 0.656: 0.659}  # SI Fig. S2, N = 2000, +- 0.0015


def samples(s):
    k = 0
    while f"sample_{k}_status" in s:
        yield {key[len(f"sample_{k}_"):]: v for key, v in s.items() if key.startswith(f"sample_{k}_")}
        k += 1


def main():
    folder = sys.argv[1]
    print("| phi_a | samples | phi_J (mean +- sem) | phi_j annealed (mean +- sem) | paper (N = 2000) | unjammed at phi_a | absorbed | cycles (max) | status |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for path in sorted(glob.glob(os.path.join(folder, "anneal_*.txt"))):
        pa = float(os.path.basename(path)[len("anneal_"):-4])
        rows = list(samples(summary(path)))
        if not rows:
            print(f"| {pa:.3f} | 0 | - | - | - | - | - | - | no samples ended |")
            continue
        phij = np.array([float(r["phi_J"]) for r in rows])
        ann = np.array([float(r["phi_j_annealed"]) for r in rows if "phi_j_annealed" in r])
        cyc = [int(r.get("anneal_cycles", 0)) for r in rows]
        absorbed = sum(int(r.get("absorbing_cycle", 0)) > 0 for r in rows)
        unjammed = sum(r.get("anneal_unjammed") == "true" for r in rows)
        ok = sum(r["status"] == "converged" for r in rows)
        sem = lambda a: a.std(ddof=1) / np.sqrt(len(a)) if len(a) > 1 else float("nan")
        paper = PAPER.get(round(pa, 3))
        print(f"| {pa:.3f} | {len(rows)} | {phij.mean():.5f} +- {sem(phij):.5f} | {ann.mean():.5f} +- {sem(ann):.5f} | "
              f"{paper if paper else '-'} | {unjammed}/{len(rows)} | {absorbed}/{len(rows)} | {max(cyc)} | {ok}/{len(rows)} converged |")


if __name__ == "__main__":
    main()
