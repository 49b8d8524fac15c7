#!/usr/bin/env python3
"""Tables of scripts/near_jamming.sh: per potential and scalar, the pressures reached with the
isostatic contact count, and the exponent of P against phi - phi_J.

phi_J is not needed: with P_k = 10^-k, the differences D_k = phi(P_k) - phi(P_k+1) of
P ~ (phi - phi_J)^a scale as P_k^(1/a), so a = 1 / slope of log D_k against log P_k, fitted over
every decade reached (least squares), and per decade from successive ratios.

    python3 scripts/analyze_near_jamming.py out/near_jamming/rows.txt
"""
import math
import sys
from collections import OrderedDict

EXPECTED = {"harmonic": 1.0, "hertzian": 1.5}


def main(path):
    lines = [l for l in open(path) if l.strip()]
    header = lines[0].strip()
    groups = OrderedDict()
    for l in lines[2:]:
        f = l.split()
        groups.setdefault((f[0], f[1]), []).append(f)
    print(header.lstrip("# ") + "\n")
    dim = 2 if header.lstrip("# ").startswith("2D") else 3
    print(f"| potential | scalar | lowest P converged | N_c - ({dim} (N - N_r) - {dim - 1}) at P = 1e-4, 1e-5, ... | "
          "exponent a of P ~ (phi - phi_J)^a (expected) | a per decade | evaluations in all | "
          "where it stops |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (pot, prec), rows in groups.items():
        ok = [r for r in rows if r[3] == "converged"]
        stop = [r for r in rows if r[3] != "converged"]
        excess = " ".join("%+d" % (int(r[6]) - int(r[7])) for r in ok)
        p = [float(r[2]) for r in ok]
        phi = [float(r[4]) for r in ok]
        d = [phi[k] - phi[k + 1] for k in range(len(phi) - 1)]
        exps, slope_a = [], float("nan")
        if len(d) >= 2 and all(x > 0 for x in d):
            exps = [1 / math.log10(d[k] / d[k + 1]) for k in range(len(d) - 1)]
            xs = [math.log10(v) for v in p[:-1]]
            ys = [math.log10(v) for v in d]
            mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
            slope = sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)
            slope_a = 1 / slope
        evals = sum(int(r[9]) for r in ok)
        why = "; ".join(f"P = {r[2]}: {r[3]}" + (f" {' '.join(r[11:])[:160]}" if len(r) > 11 else "") for r in stop) or "-"
        print(f"| {pot} | {prec} | {p[-1] if p else '-'} | {excess} | "
              f"{slope_a:.4f} ({EXPECTED.get(pot, float('nan'))}) | {', '.join(f'{e:.3f}' for e in exps)} | {evals} | {why} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/near_jamming/rows.txt")
