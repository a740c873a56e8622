#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Overlay one gauge's speed from several runs: a solver or mesh comparison on one plot.

Usage: python3 scripts/plot_gauges.py OUT.png GAUGE RUN_DIR[=LABEL] [RUN_DIR[=LABEL] ...]
       [--mark VALUE=LABEL ...] [--title TEXT]

Each RUN_DIR holds gauges/GAUGE.csv (time, then the velocity components); the plot shows the
speed |v| against time in us. A --mark draws a horizontal line at VALUE m/s (a measured
residual velocity, say). The final speed of each run is printed.
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def speed(run, gauge):
    path = os.path.join(run, "gauges", gauge + ".csv")
    with open(path) as f:
        rows = list(csv.reader(f))[1:]
    if not rows:
        sys.exit(f"error: {path} holds no samples")
    t = [float(r[0]) * 1e6 for r in rows]
    v = [math.sqrt(sum(float(x) ** 2 for x in r[1:])) for r in rows]
    return t, v


def main(argv):
    marks, title, runs = [], None, []
    i = 2
    while i < len(argv):
        if argv[i] in ("--mark", "--title"):
            if i + 1 >= len(argv):
                sys.exit(f"error: {argv[i]} needs a value")
            if argv[i] == "--mark":
                value, _, label = argv[i + 1].partition("=")
                marks.append((float(value), label))
            else:
                title = argv[i + 1]
            i += 2
            continue
        runs.append(argv[i])
        i += 1
    if len(argv) < 3 or not runs[1:]:
        sys.exit(__doc__)
    out, gauge = argv[1], runs[0]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for spec in runs[1:]:
        run, _, label = spec.partition("=")
        t, v = speed(run, gauge)
        ax.plot(t, v, label=label or os.path.basename(os.path.normpath(run)))
        print(f"{label or run}: {v[-1]:.1f} m/s at {t[-1]:.1f} us")
    for value, label in marks:
        ax.axhline(value, color="k", ls="--", lw=0.8)
        ax.text(0.99, value, label, transform=ax.get_yaxis_transform(), ha="right", va="bottom",
                fontsize=8)
    ax.set_xlabel("time (us)")
    ax.set_ylabel(f"speed of gauge '{gauge}' (m/s)")
    ax.set_ylim(bottom=0)
    if title:
        ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main(sys.argv)
