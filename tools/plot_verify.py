#!/usr/bin/python3
"""Verification figure in the form of the paper's: 6-DOF track against the 3-DOF reference
model for a zig-zag (a) and an in-place spin (b).

usage: tools/plot_verify.py OUT.png ZIGZAG_DIR SPIN_DIR [TITLE]
Each DIR is the --out folder of `usvsim verify` (verify_tracks.csv, verify.json).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(d):
    with open(os.path.join(d, "verify_tracks.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(d, "verify.json")) as f:
        v = json.load(f)
    return rows, v


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    out, dirs = sys.argv[1], sys.argv[2:4]
    title = sys.argv[4] if len(sys.argv) > 4 else ""
    fig, axes = plt.subplots(1, 2, figsize=(11, 5))
    for ax, d, label in zip(axes, dirs, ["(a) zig-zag", "(b) in-place spin"]):
        rows, v = load(d)
        ax.plot([float(r["y_3dof[m]"]) for r in rows], [float(r["x_3dof[m]"]) for r in rows], "k--",
                lw=1.5, label="3-DOF reference model")
        ax.plot([float(r["y_6dof[m]"]) for r in rows], [float(r["x_6dof[m]"]) for r in rows], lw=1.2,
                label="usvsim 6-DOF")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("east y [m]")
        ax.set_ylabel("north x [m]")
        ax.set_title(f"{label}: RMS error {v['position_rms_error_m']:.2f} m over "
                     f"{v['distance_travelled_m']:.0f} m, heading {v['heading_rms_error_deg']:.1f}°",
                     fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
