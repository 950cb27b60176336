#!/usr/bin/env python3
"""Robot motions side by side, as in Fig. 4 of the KEF paper: for each motion, the arm drawn in 3-D at a few
instants (the link origins of `kef time --poses-out`, each joined to its parent's) with the tool's path, and below
them the torque and the kinetic energy over time of every motion (the torques of `kef time --out`).

usage: plot_trajectory.py --motion LABEL=TRAJECTORY.csv,POSES.csv [--motion ...] --out FIGURE.png
                          [--title TEXT] [--poses N] [--tool LINK]
Each motion's trajectory CSV holds t, q.., qd.., qdd.., tau.. (kef time --out) and its poses CSV t, kinetic_energy,
LINK.x, LINK.y, LINK.z, ... with a '# parents: LINK=PARENT ...' line (kef time --poses-out), at the same samples.
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    sys.exit(f"plot_trajectory.py: {message}")


def read_csv(filename):
    """(comment lines, header names, rows of floats) of a kef CSV: '#' lines, one header line, numbers."""
    if not os.path.exists(filename):
        fail(f"{filename}: no such file")
    comments, header, rows = [], None, []
    with open(filename) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                comments.append(line)
            elif header is None:
                header = line.split(",")
            else:
                try:
                    row = [float(x) for x in line.split(",")]
                except ValueError:
                    fail(f"{filename}:{number}: expected {len(header)} comma-separated numbers")
                if len(row) != len(header):
                    fail(f"{filename}:{number}: {len(row)} numbers; expected {len(header)} (the header's)")
                rows.append(row)
    if header is None or len(rows) < 2:
        fail(f"{filename}: expected a header line and at least 2 rows")
    return comments, header, rows


def read_motion(spec):
    """The label, times, torque norms, kinetic energies, link origins and parents of LABEL=TRAJ.csv,POSES.csv."""
    if "=" not in spec or "," not in spec.split("=", 1)[1]:
        fail(f"--motion {spec}: expected LABEL=TRAJECTORY.csv,POSES.csv")
    label, files = spec.split("=", 1)
    trajectory_file, poses_file = files.split(",", 1)
    _, header, rows = read_csv(trajectory_file)
    joints = (len(header) - 1) // 4
    if len(header) != 1 + 4 * joints or joints < 1 or header[0] != "t":
        fail(f"{trajectory_file}: expected the columns t, q.., qd.., qdd.., tau.. of kef time --out")
    comments, pose_header, pose_rows = read_csv(poses_file)
    if pose_header[:2] != ["t", "kinetic_energy"] or (len(pose_header) - 2) % 3 != 0:
        fail(f"{poses_file}: expected the columns t, kinetic_energy, LINK.x, LINK.y, LINK.z, ... of kef time --poses-out")
    if len(pose_rows) != len(rows):
        fail(f"{poses_file}: {len(pose_rows)} samples; expected {len(rows)} (those of {trajectory_file})")
    links = [name[:-2] for name in pose_header[2::3]]
    parents = {}
    for line in comments:
        if line.startswith("# parents:"):
            for entry in line[len("# parents:"):].split():
                child, _, parent = entry.partition("=")
                parents[child] = parent
    times = [r[0] for r in rows]
    torque = [math.sqrt(sum(x * x for x in r[1 + 3 * joints:])) for r in rows]
    kinetic = [r[1] for r in pose_rows]
    origins = [{links[i]: r[2 + 3 * i:5 + 3 * i] for i in range(len(links))} for r in pose_rows]
    rms = math.sqrt(sum(0.5 * (a * a + b * b) * (t1 - t0)
                        for a, b, t0, t1 in zip(torque, torque[1:], times, times[1:])) / times[-1])
    return {"label": label, "t": times, "torque": torque, "kinetic": kinetic, "origins": origins,
            "parents": parents, "rms": rms}


def draw_arm(ax, motion, poses, tool):
    """The arm at \\p poses instants (link to parent), lighter earlier, and the tool's path."""
    origins, parents = motion["origins"], motion["parents"]
    count = len(origins)
    picks = sorted({round(k * (count - 1) / max(poses - 1, 1)) for k in range(poses)})
    for n, k in enumerate(picks):
        shade = 0.25 + 0.75 * n / max(len(picks) - 1, 1)
        for child, parent in parents.items():
            if parent in origins[k] and child in origins[k]:
                a, b = origins[k][parent], origins[k][child]
                ax.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], color=(0.1, 0.3, 0.7, shade), linewidth=2.5)
    if tool in origins[0]:
        path = [o[tool] for o in origins]
        ax.plot([p[0] for p in path], [p[1] for p in path], [p[2] for p in path], color="tab:red", linewidth=1.5,
                label=f"{tool} path")
        ax.legend(loc="upper left", fontsize=7)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(f"{motion['label']}\nRMS torque {motion['rms']:.4g} N m", fontsize=9)


def equal_limits(axes, motions):
    """The same cube of space on every 3-D axis, so that the motions compare at one scale."""
    points = [p for m in motions for o in m["origins"] for p in o.values()]
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    half = max(h - l for l, h in zip(lo, hi)) / 2.0 or 0.5
    for ax in axes:
        centre = [(l + h) / 2.0 for l, h in zip(lo, hi)]
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_zlim(centre[2] - half, centre[2] + half)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--motion", action="append", default=[],
                        help="LABEL=TRAJECTORY.csv,POSES.csv of kef time --out and --poses-out (repeatable)")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="", help="figure title")
    parser.add_argument("--poses", type=int, default=6, help="arm poses drawn per motion (default 6)")
    parser.add_argument("--tool", default="panda_hand_tcp", help="link whose path is drawn (default panda_hand_tcp)")
    args = parser.parse_args()
    if not args.motion:
        fail("expected at least one --motion")
    if args.poses < 1:
        fail(f"--poses {args.poses}: expected at least 1")
    motions = [read_motion(spec) for spec in args.motion]
    width = max(len(m["label"]) for m in motions)
    print(f"{'motion':{width}s} {'duration_s':>10s} {'rms_torque':>11s} {'peak_torque':>11s} {'kinetic_mean':>12s}")
    for m in motions:
        t = m["t"]
        mean = sum(0.5 * (a + b) * (t1 - t0) for a, b, t0, t1 in zip(m["kinetic"], m["kinetic"][1:], t, t[1:])) / t[-1]
        print(f"{m['label']:{width}s} {t[-1]:10.4f} {m['rms']:11.4g} {max(m['torque']):11.4g} {mean:12.5g}")

    # The arms in the top row, one per motion; below them the torque and the kinetic energy side by side (two
    # columns at least, so that one motion gets both plots).
    columns = max(len(motions), 2)
    fig = plt.figure(figsize=(5 * columns, 8.5), constrained_layout=True)
    grid = fig.add_gridspec(2, 2 * columns, height_ratios=[3, 2])
    arms = []
    for k, motion in enumerate(motions):
        width = 2 * columns // len(motions)
        ax = fig.add_subplot(grid[0, k * width:(k + 1) * width], projection="3d")
        draw_arm(ax, motion, args.poses, args.tool)
        arms.append(ax)
    equal_limits(arms, motions)
    torque_ax = fig.add_subplot(grid[1, :columns])
    energy_ax = fig.add_subplot(grid[1, columns:])
    for motion in motions:
        torque_ax.plot(motion["t"], motion["torque"], label=motion["label"])
        energy_ax.plot(motion["t"], motion["kinetic"], label=motion["label"])
    torque_ax.set_xlabel("t (s)")
    torque_ax.set_ylabel("|tau| (N m)")
    torque_ax.set_title("joint torque norm", fontsize=9)
    energy_ax.set_xlabel("t (s)")
    energy_ax.set_ylabel("kinetic energy (J)")
    energy_ax.set_title("kinetic energy 1/2 qd^T M(q) qd", fontsize=9)
    for ax in (torque_ax, energy_ax):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    if args.title:
        fig.suptitle(args.title, fontsize=10)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
