#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Extent of the damaged zone on the faces of a plate, from one 3D particle frame.

usage: damage_extent.py FRAME.vtu --body K --faces Z_REAR_MM Z_FRONT_MM [--threshold D]
       [--eroded-strain EPS]
Takes the particles of body K (the 'body' field) in the layer of one particle spacing under each
face (the plate's normal is z, its impact axis is x = y = 0), bins them in rings one spacing
wide around the axis, and prints the radius out to which every ring has at least half of its
particles at damage >= D (default 0.9) or is empty (a hole): the contiguous crater or spall zone, blind to damage at
clamped edges. For a quarter model the diameter is twice that radius.

A frame of finite elements (cells, solver: fem) is read by cell: each element's centroid, body
and damage. An eroded element counts as damaged (a hole); frames without the `eroded` field can
name the erosion strain instead (--eroded-strain EPS: an element whose plastic strain reached
EPS has gone).
"""
import sys

import numpy as np

from plot_frame import read_vtu


def main(argv):
    if len(argv) < 2 or "--faces" not in argv or "--body" not in argv:
        print(__doc__)
        return 2
    arrays = read_vtu(argv[1])
    body = int(argv[argv.index("--body") + 1])
    rear, front = (float(v) * 1e-3 for v in argv[argv.index("--faces") + 1:argv.index("--faces") + 3])
    threshold = float(argv[argv.index("--threshold") + 1]) if "--threshold" in argv else 0.9
    pts_all = arrays["Points"]
    if "connectivity" in arrays and len(arrays["damage"]) == len(arrays["offsets"]):
        # finite elements: the centroid of each cell, and eroded cells as holes
        ends = arrays["offsets"].astype(int)
        starts = np.concatenate(([0], ends[:-1]))
        conn = arrays["connectivity"].astype(int)
        pts_all = np.array([pts_all[conn[a:b]].mean(axis=0) for a, b in zip(starts, ends)])
        gone = np.zeros(len(ends), dtype=bool)
        if "eroded" in arrays:
            gone |= arrays["eroded"].astype(int) == 1
        if "--eroded-strain" in argv:
            gone |= arrays["plastic_strain"] >= float(argv[argv.index("--eroded-strain") + 1])
        arrays["damage"] = np.where(gone, 1.0, arrays["damage"])
    mine = arrays["body"].astype(int) == body
    pts, damage = pts_all[mine], arrays["damage"][mine]
    spacing = ((front - rear) * np.ptp(pts[:, 0]) * np.ptp(pts[:, 1]) / len(pts)) ** (1.0 / 3.0)
    radius = np.hypot(pts[:, 0], pts[:, 1])
    for name, z0, sign in (("front", front, -1), ("rear", rear, 1)):
        layer = (sign * (pts[:, 2] - z0) >= 0) & (sign * (pts[:, 2] - z0) <= spacing)
        hit = layer & (damage >= threshold)
        r, r_max = 0.0, radius[layer].max() if layer.any() else 0.0
        while r < r_max:
            ring = layer & (radius >= r) & (radius < r + spacing)
            # an empty ring is a hole: the material has been pushed out of the layer
            if ring.any() and np.count_nonzero(ring & hit) < 0.5 * np.count_nonzero(ring):
                break
            r += spacing
        print(f"{name} face: {hit.sum()} of {layer.sum()} layer particles with D >= {threshold};"
              f" contiguous damaged radius {r * 1e3:.1f} mm (diameter {2 * r * 1e3:.1f} mm)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
