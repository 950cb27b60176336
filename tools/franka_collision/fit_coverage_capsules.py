#!/usr/bin/python3
"""Fits, once and by hand, the *coverage capsules* of ompl_kef's Franka collision model.

Franka's published self-collision capsules (franka_ros franka_arm.xacro / franka_hand.xacro, listed in
../shared/reference/franka/SOURCES.md) are meant to be used together: one link's capsule covers part of its
neighbour's body. Taken link by link they leave vertices of Franka's own collision meshes far outside (up to
0.14 m for link2, 0.11 m even with the 3 cm safety distance). So that each link's geometry is conservative on its
own, the collision model adds to each link one capsule per joint housing: around the link's own joint axis and
around its child joint's axis (link7: the flange's diagonal and its axis). This script fits those capsules -- each
vertex goes to the nearest axis; per axis, the axis line may shift by up to 4 cm sideways, and the smallest-volume
capsule on it that contains the vertices is kept -- and prints them for make_franka_collision.cpp's table, rounded
outward to the millimetre. Needs python3-numpy (Debian). It reads the reference meshes, which stay outside the repository; only the fitted
numbers are kept.

usage: fit_coverage_capsules.py ../shared/reference/franka/meshes/collision
"""
import math
import struct
import sys

import numpy as np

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
    "link7": [((0, 0, 0.08), (math.sqrt(0.5), math.sqrt(0.5), 0)), ((0, 0, 0), (0, 0, 1))],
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


# link5 (forearm and wrist): the wrist housing around joint 6's axis (link5's y) takes every vertex above
# z = -0.055; grouping by nearest axis would stretch the forearm capsule into the wrist, where the hand passes.
SPLIT_Z = {"link5": -0.055}


def distance_to_axis(points, axis):
    p, d = np.array(axis[0], float), np.array(axis[1], float)
    w = points - p
    t = w @ d
    return np.sqrt(np.maximum(0.0, (w * w).sum(1) - t * t))


def fit(points, axis):
    """Smallest-volume capsule with its axis parallel to `axis`, shifted sideways by up to 4 cm."""
    p, d = np.array(axis[0], float), np.array(axis[1], float)
    u = np.cross(d, [1.0, 0.0, 0.0])
    if np.linalg.norm(u) < 1e-6:
        u = np.cross(d, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(d, u)
    best = None
    for du in np.linspace(-0.04, 0.04, 17):
        for dv in np.linspace(-0.04, 0.04, 17):
            origin = p + du * u + dv * v
            t = (points - origin) @ d
            tmin, tmax = t.min(), t.max()
            for k in range(40):
                inset = 0.5 * (tmax - tmin) * k / 39
                a, b = tmin + inset, tmax - inset
                nearest = origin + np.outer(np.clip(t, a, b), d)
                r = np.sqrt(((points - nearest) ** 2).sum(1)).max()
                volume = math.pi * r * r * (b - a) + 4.0 / 3.0 * math.pi * r ** 3
                if best is None or volume < best[0]:
                    best = (volume, origin + 0.5 * (a + b) * d, r, b - a)
    _, centre, r, length = best
    # Round outward: the radius up by at least half a millimetre, the length up to the millimetre.
    return centre, d, math.ceil(r * 1000 + 0.5) / 1000, math.ceil(length * 1000) / 1000


def main():
    folder = sys.argv[1]
    for link, axes in AXES.items():
        points = np.array(read_stl_vertices(f"{folder}/{link}.stl"))
        if link in SPLIT_Z:
            nearest = (points[:, 2] >= SPLIT_Z[link]).astype(int)
        else:
            nearest = np.argmin(np.stack([distance_to_axis(points, a) for a in axes], 1), 1)
        for j, axis in enumerate(axes):
            group = points[nearest == j]
            if len(group):
                c, d, r, length = fit(group, axis)
                print(f'add("{link}", {{{{{c[0]:.4f}, {c[1]:.4f}, {c[2]:.4f}}}, '
                      f'{{{d[0]:.4f}, {d[1]:.4f}, {d[2]:.4f}}}, {r:.3f}, {length:.3f}}});')


if __name__ == "__main__":
    main()
