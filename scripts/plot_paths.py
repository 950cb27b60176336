#!/usr/bin/env python3
"""Planned 2-D paths on top of a kinetic energy field: the field written by `kef field --out` (contours, obstacles
in black, as scripts/plot_field.py draws them) with any number of joint-space paths (`kef plan --out`,
`kef field --path-out`) drawn over it, each with its label.

usage: plot_paths.py --field FIELD.csv --path LABEL=PATH.csv [--path ...] --out FIGURE.png [--title TEXT]
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_field import draw_base, read_field, read_path  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--field", required=True, help="CSV written by kef field --out (2-D)")
    parser.add_argument("--path", action="append", default=[], help="LABEL=FILE.csv, a path to draw (repeatable)")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="", help="figure title")
    args = parser.parse_args()

    counts, seeds, cols, meta = read_field(args.field)
    fig, ax = plt.subplots(figsize=(7, 6), constrained_layout=True)
    cf = draw_base(ax, cols, seeds)
    fig.colorbar(cf, ax=ax, shrink=0.85, label="U (kinetic energy field)")
    styles = ["-", "--", "-.", ":"]
    colors = ["orange", "white", "tab:red", "tab:cyan", "magenta", "yellow"]
    for k, spec in enumerate(args.path):
        if "=" not in spec:
            sys.exit(f"plot_paths.py: --path {spec}: expected LABEL=FILE.csv")
        label, filename = spec.split("=", 1)
        if not os.path.exists(filename):
            sys.exit(f"plot_paths.py: --path {spec}: no such file")
        p = read_path(filename)
        if p.ndim != 2 or p.shape[1] != 2:
            sys.exit(f"plot_paths.py: {filename}: expected 2 columns (a planar2 path)")
        ax.plot(p[:, 0], p[:, 1], styles[k % len(styles)], color=colors[k % len(colors)], linewidth=2.0, label=label)
        ax.plot(p[-1, 0], p[-1, 1], "o", color=colors[k % len(colors)], markeredgecolor="black", markersize=5)
    ax.set_xlim(cols["q0"][0, 0], cols["q0"][0, -1])
    ax.set_ylim(cols["q1"][0, 0], cols["q1"][-1, 0])
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(args.title or f"paths on the field ({counts[0]}x{counts[1]})")
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
