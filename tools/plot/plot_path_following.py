#!/usr/bin/python3
"""Plots one path-following run from its per-tick trace CSV (omni-experiment --trace or
omni-sim-demo --trace): reference and travelled path, distance and orientation errors over time,
and the wheel speeds against the 1.9 m/s limit. Writes one PNG.

  tools/plot/plot_path_following.py TRACE.csv OUT.png [--title TEXT] [--path eight|eight-dribbling|sinusoid|circle]
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def reference(name):
    """The named reference paths of common/core/paths, sampled (for the picture only)."""
    n = 2000
    if name == "eight":
        return [(1.8 * math.sin(2 * p), 1.2 * math.sin(p)) for p in (2 * math.pi * i / n for i in range(n + 1))]
    if name == "eight-dribbling":
        return [(1.8 * math.sin(2 * p), 1.0 * math.sin(p)) for p in (2 * math.pi * i / n for i in range(n + 1))]
    if name == "sinusoid":
        return [(p, math.sin(1.5 * p)) for p in (-2 * math.pi / 3 + 4 * math.pi / 3 * i / n for i in range(n + 1))]
    if name == "circle":
        return [(math.cos(a), math.sin(a)) for a in (2 * math.pi * i / n for i in range(n + 1))]
    return []


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trace")
    ap.add_argument("out")
    ap.add_argument("--title", default="")
    ap.add_argument("--path", default="eight")
    a = ap.parse_args()
    try:
        rows = list(csv.DictReader(open(a.trace)))
    except OSError as e:
        sys.exit(f"plot_path_following: cannot read {a.trace}: {e}")
    if not rows:
        sys.exit(f"plot_path_following: {a.trace} has no rows")
    col = lambda k: [float(r[k]) for r in rows]
    t, x, y = col("t"), col("x"), col("y")
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    ref = reference(a.path)
    if ref:
        ax[0][0].plot([p[0] for p in ref], [p[1] for p in ref], "k--", lw=1, label="reference")
    ax[0][0].plot(x, y, "b", lw=1, label="robot (ground truth)")
    ax[0][0].set_aspect("equal")
    ax[0][0].set_xlabel("x [m]"); ax[0][0].set_ylabel("y [m]"); ax[0][0].legend(loc="upper right")
    ax[0][0].set_title("(a) reference and travelled path")
    ax[0][1].plot(t, col("distance_error"), "b", lw=1)
    ax[0][1].set_xlabel("t [s]"); ax[0][1].set_ylabel("x_n [m]"); ax[0][1].set_title("(b) distance error")
    ax[1][0].plot(t, col("orientation_error"), "r", lw=1)
    ax[1][0].set_xlabel("t [s]"); ax[1][0].set_ylabel("θ_d − θ [rad]"); ax[1][0].set_title("(c) orientation error")
    for k, c in (("q1", "tab:blue"), ("q2", "tab:orange"), ("q3", "tab:green")):
        ax[1][1].plot(t, col(k), c, lw=0.8, label=k)
    for lim in (1.9, -1.9):
        ax[1][1].axhline(lim, color="k", ls=":", lw=1)
    ax[1][1].set_xlabel("t [s]"); ax[1][1].set_ylabel("wheel speed [m/s]"); ax[1][1].legend(loc="upper right")
    ax[1][1].set_title("(d) wheel speeds (limit 1.9 m/s)")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=80)


if __name__ == "__main__":
    main()
