#!/usr/bin/env python3
"""Fits, once and by hand, the *coverage capsules* of ompl_kef's Franka collision model.

Franka's published self-collision capsules (franka_ros franka_arm.xacro / franka_hand.xacro, listed in
../shared/reference/franka/SOURCES.md) are meant to be used together: one link's capsule covers part of its
neighbour's body. Taken link by link they leave vertices of Franka's own collision meshes far outside (up to
0.14 m for link2, 0.11 m even with the 3 cm safety distance). So that each link's geometry is conservative on its
own, the collision model adds to each link one capsule per joint housing: around the link's own joint axis and
around its child joint's axis. This script fits those capsules (segment on the axis, smallest-volume capsule that
contains the link mesh's vertices nearest that axis) and prints them for make_franka_collision.cpp's table, rounded
outward to the millimetre. It reads the reference meshes, which stay outside the repository; only the fitted
numbers are kept.

usage: fit_coverage_capsules.py ../shared/reference/franka/meshes/collision
"""
import math
import struct
import sys

# Axes of each link's joint housings in its own frame (point, unit direction), from the Panda kinematics:
# the link's own joint axis is z through the origin; the child joint's axis is the child frame's z.
AXES = {
    "link0": [((0, 0, 0), (0, 0, 1)), ((0, 0, 0.06), (1, 0, 0))],
    "link1": [((0, 0, 0), (0, 0, 1)), ((0, 0, 0), (0, 1, 0))],
    "link2": [((0, 0, 0), (0, 0, 1)), ((0, -0.316, 0), (0, 1, 0))],
    "link3": [((0, 0, 0), (0, 0, 1)), ((0.0825, 0, 0), (0, 1, 0))],
    "link4": [((0, 0, 0), (0, 0, 1)), ((-0.0825, 0.384, 0), (0, 1, 0))],
    "link5": [((0, 0, 0), (0, 0, 1)), ((0, 0, 0), (0, 1, 0))],
    "link6": [((0, 0, 0), (0, 0, 1)), ((0.088, 0, 0), (0, 1, 0))],
    "link7": [((0, 0, 0), (0, 0, 1))],
    "hand": [((0, 0, 0), (0, 0, 1)), ((0, 0, 0.04), (0, 1, 0))],
}


def read_stl_vertices(path):
    data = open(path, "rb").read()
    count = struct.unpack("<I", data[80:84])[0]
    vertices = set()
    for i in range(count):
        values = struct.unpack("<12f", data[84 + 50 * i : 84 + 50 * i + 48])
        vertices.update([values[3:6], values[6:9], values[9:12]])
    return sorted(vertices)


def project(v, axis):
    p, d = axis
    w = [v[i] - p[i] for i in range(3)]
    t = sum(w[i] * d[i] for i in range(3))
    return t, math.sqrt(max(0.0, sum(x * x for x in w) - t * t))


def outside_distance(v, a, b, r):
    ab = [b[i] - a[i] for i in range(3)]
    length2 = sum(x * x for x in ab)
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, sum((v[i] - a[i]) * ab[i] for i in range(3)) / length2))
    return math.dist(v, [a[i] + t * ab[i] for i in range(3)]) - r


def fit(vertices, axis):
    p, d = axis
    ts = [project(v, axis)[0] for v in vertices]
    tmin, tmax = min(ts), max(ts)
    best = None
    for k in range(80):
        inset = 0.0025 * k
        t0, t1 = tmin + inset, tmax - inset
        if t0 > t1:
            t0 = t1 = 0.5 * (tmin + tmax)
        a = [p[i] + t0 * d[i] for i in range(3)]
        b = [p[i] + t1 * d[i] for i in range(3)]
        r = max(outside_distance(v, a, b, 0.0) for v in vertices)
        volume = math.pi * r * r * (t1 - t0) + 4.0 / 3.0 * math.pi * r ** 3
        if best is None or volume < best[0]:
            best = (volume, t0, t1, r)
    _, t0, t1, r = best
    centre = [p[i] + 0.5 * (t0 + t1) * d[i] for i in range(3)]
    # Round outward: the length and radius up to the next millimetre.
    return centre, d, math.ceil(r * 1000 + 0.5) / 1000, math.ceil((t1 - t0) * 1000) / 1000


def main():
    folder = sys.argv[1]
    for link, axes in AXES.items():
        vertices = read_stl_vertices(f"{folder}/{link}.stl")
        groups = [[] for _ in axes]
        for v in vertices:
            groups[min(range(len(axes)), key=lambda j: project(v, axes[j])[1])].append(v)
        for axis, group in zip(axes, groups):
            if group:
                c, d, r, length = fit(group, axis)
                print(f"{link}: centre ({c[0]:.4f}, {c[1]:.4f}, {c[2]:.4f}) dir {d} r {r:.3f} L {length:.3f}")


if __name__ == "__main__":
    main()
