#!/usr/bin/python3
"""Renders frames of a jampack trajectory (jampack-shear --trajectory, io/trajectory.hpp) as
slices through the shear plane: the spheres cut by the plane y = L_y / 2 drawn as discs in
(x, z) (x the flow, z the gradient direction), coloured by their number of contacts, rattlers
in grey. One panel per frame.

usage: render_frames.py TRAJECTORY.xyz OUT.png STEP [STEP ...]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle
import numpy as np


def frames(path):
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            n = int(line)
            comment = f.readline()
            rows = [f.readline().split() for _ in range(n)]
            keys = dict(kv.split("=", 1) for kv in comment.replace('"', "").split() if "=" in kv)
            lattice = [float(v) for v in comment.split('Lattice="')[1].split('"')[0].split()]
            yield int(keys["step"]), float(keys["strain"]), np.array(lattice).reshape(3, 3), rows


def main():
    path, out = sys.argv[1], sys.argv[2]
    wanted = [int(s) for s in sys.argv[3:]]
    chosen = {step: (g, cell, rows) for step, g, cell, rows in frames(path) if step in wanted}
    missing = [s for s in wanted if s not in chosen]
    if missing:
        sys.exit(f"render_frames.py: no frame with step {missing} in {path}")
    fig, axes = plt.subplots(1, len(wanted), figsize=(5 * len(wanted), 5), squeeze=False)
    for ax, step in zip(axes[0], wanted):
        g, cell, rows = chosen[step]
        pos = np.array([[float(r[1]), float(r[2]), float(r[3])] for r in rows])
        rad = np.array([float(r[4]) for r in rows])
        contacts = np.array([int(r[8]) for r in rows])
        rattler = np.array([r[9] == "1" for r in rows])
        ly = cell[1][1]
        dy = pos[:, 1] - ly / 2
        cut = np.abs(dy) < rad
        discs = [Circle((x, z), np.sqrt(r * r - d * d)) for x, z, r, d in zip(pos[cut, 0], pos[cut, 2], rad[cut], dy[cut])]
        colours = np.where(rattler[cut], np.nan, contacts[cut])
        pc = PatchCollection(discs, cmap="viridis", edgecolor="k", linewidth=0.3)
        pc.set_array(np.ma.masked_invalid(colours))
        pc.set_clim(0, 12)
        pc.cmap.set_bad("lightgrey")
        ax.add_collection(pc)
        ax.set_xlim(min(0, cell[2][0]), cell[0][0] + max(0, cell[2][0]))
        ax.set_ylim(0, cell[2][2])
        ax.set_aspect("equal")
        ax.set_xlabel("x (flow)")
        ax.set_ylabel("z (gradient)")
        ax.set_title(f"gamma = {g:.3f}: {int(rattler.sum())} rattlers of {len(rows)}")
        fig.colorbar(pc, ax=ax, shrink=0.8, label="contacts (grey: rattler)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
