#!/usr/bin/env python3
"""Figures of a kinetic energy field written by `kef field --out` (and a geodesic by `--path-out`), in the
manner of Fig. 1(b)-(d) and Fig. 2 of the KEF paper: (b) the energy field U as contours, (c) the geodesic flow
-M^-1 grad U as streamlines, (d) the geodesic against the straight joint-space line. Obstacles (forbidden nodes)
are drawn black. 2-D fields only.

usage: plot_field.py --field FIELD.csv [--path PATH.csv] --out FIGURE.png [--title TEXT]
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_field(filename):
    """The grid counts, seeds and per-node columns (q0, q1, U, v0, v1, forbidden) of a field CSV."""
    meta = {}
    rows = []
    header = None
    with open(filename) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                parts = line[1:].strip().split(" ", 1)
                if len(parts) == 2:
                    meta.setdefault(parts[0], parts[1])
                continue
            if header is None:
                header = line.split(",")
                continue
            rows.append([float(x) for x in line.split(",")])
    if header != ["q0", "q1", "U", "v0", "v1", "forbidden"]:
        sys.exit(f"plot_field.py: {filename}: expected the columns of a 2-D `kef field --out` file, got {header}")
    counts = [int(n) for n in meta["grid"].split(",")]
    seeds = [[float(x) for x in s.split(",")] for s in meta.get("seeds", "").split(";") if s]
    data = np.array(rows)
    if data.shape[0] != counts[0] * counts[1]:
        sys.exit(f"plot_field.py: {filename}: {data.shape[0]} rows; expected {counts[0]} x {counts[1]}")
    cols = {name: data[:, i].reshape(counts[1], counts[0]) for i, name in enumerate(header)}
    return counts, seeds, cols, meta


def read_path(filename):
    pts = []
    with open(filename) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                pts.append([float(x) for x in line.split(",")])
    return np.array(pts)


def draw_base(ax, cols, seeds, filled=True):
    q0, q1, U = cols["q0"], cols["q1"], cols["U"]
    Um = np.ma.masked_invalid(np.where(np.isfinite(U), U, np.nan))
    if filled:
        cf = ax.contourf(q0, q1, Um, levels=30, cmap="viridis")
    else:
        cf = None
    ax.contour(q0, q1, Um, levels=15, colors="white" if filled else "grey", linewidths=0.5)
    forbidden = cols["forbidden"]
    if forbidden.any():
        ax.contourf(q0, q1, forbidden, levels=[0.5, 1.5], colors="black")
    for s in seeds:
        ax.plot(s[0], s[1], "r*", markersize=12, markeredgecolor="white", label="source $q_s$")
    ax.set_xlabel("$q_1$ (rad)")
    ax.set_ylabel("$q_2$ (rad)")
    ax.set_aspect("equal")
    return cf


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--field", required=True, help="CSV written by kef field --out")
    parser.add_argument("--path", help="geodesic CSV written by kef field --path-out")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="", help="figure title")
    args = parser.parse_args()

    counts, seeds, cols, meta = read_field(args.field)
    path = read_path(args.path) if args.path else None

    panels = 3 if path is not None else 2
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.8), constrained_layout=True)

    ax = axes[0]
    cf = draw_base(ax, cols, seeds)
    fig.colorbar(cf, ax=ax, shrink=0.85, label="U (kinetic energy field)")
    ax.set_title("(b) energy field U")

    ax = axes[1]
    draw_base(ax, cols, seeds, filled=False)
    x, y = cols["q0"][0, :], cols["q1"][:, 0]
    v0, v1 = -cols["v0"], -cols["v1"]
    speed = np.hypot(v0, v1)
    with np.errstate(invalid="ignore", divide="ignore"):
        u, v = np.where(speed > 0, v0 / speed, 0.0), np.where(speed > 0, v1 / speed, 0.0)
    u, v = np.nan_to_num(u), np.nan_to_num(v)
    ax.streamplot(x, y, u, v, density=1.4, color="tab:purple", linewidth=0.7, arrowsize=0.8)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    ax.set_title("(c) geodesic flow $-M^{-1}\\nabla U$")

    if path is not None:
        ax = axes[2]
        cf = draw_base(ax, cols, seeds)
        ax.plot(path[:, 0], path[:, 1], "-", color="orange", linewidth=2.2, label="geodesic")
        if seeds:
            ax.plot([path[0, 0], seeds[0][0]], [path[0, 1], seeds[0][1]], "--", color="white", linewidth=1.8,
                    label="straight line")
        ax.plot(path[0, 0], path[0, 1], "o", color="orange", markeredgecolor="black", label="goal")
        ax.legend(loc="lower right", fontsize=8)
        ax.set_title("(d) geodesic vs straight line")

    title = args.title or f"{meta.get('robot', '')} grid {counts[0]}x{counts[1]}"
    fig.suptitle(title)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
