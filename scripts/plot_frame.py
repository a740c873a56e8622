#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Scatter plot of one particle frame (a .vtu written by shatter) coloured by a field.

usage: plot_frame.py FRAME.vtu OUT.png [FIELD] [--component K] [--slice AXIS=VALUE_MM]
FIELD is a point-data array name (default: the first one). 2D frames and, without --slice, 3D
frames are projected on the x-y plane. --slice y=0 keeps the particles of a 3D frame within one
mean particle spacing of the plane y = 0 mm and plots them on the two other axes.
"""
import sys

import meshio
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

# VTK's numbers for the cell types that shatter writes, by meshio's names.
VTK_TYPES = {"vertex": 1, "line": 3, "triangle": 5, "quad": 9, "tetra": 10, "hexahedron": 12}


def read_vtu(path):
    """The arrays of a .vtu frame written by shatter, read with meshio: "Points" (N x 3), the
    cells as VTK lays them out ("connectivity", "offsets", "types", in the file's order) and
    every point- or cell-data array by its name (cell data in the cells' order)."""
    mesh = meshio.read(path)
    arrays = {"Points": mesh.points}
    if mesh.cells:
        for block in mesh.cells:
            if block.type not in VTK_TYPES:
                raise ValueError(f"{path}: cells of type {block.type} are not shatter's")
        sizes = np.concatenate([np.full(len(b.data), b.data.shape[1]) for b in mesh.cells])
        arrays["connectivity"] = np.concatenate([b.data.ravel() for b in mesh.cells])
        arrays["offsets"] = np.cumsum(sizes)
        arrays["types"] = np.concatenate(
            [np.full(len(b.data), VTK_TYPES[b.type], dtype=np.uint8) for b in mesh.cells])
    arrays.update(mesh.point_data)
    for name, blocks in mesh.cell_data.items():
        arrays[name] = np.concatenate(blocks)
    # a one-component array as a vector, as the file lays it out
    return {k: v[:, 0] if v.ndim == 2 and v.shape[1] == 1 else v for k, v in arrays.items()}


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    arrays = read_vtu(argv[1])
    fields = [k for k in arrays if k not in ("Points", "connectivity", "offsets", "types")]
    field = argv[3] if len(argv) > 3 and not argv[3].startswith("--") else fields[0]
    values = arrays[field]
    if values.ndim > 1:
        comp = int(argv[argv.index("--component") + 1]) if "--component" in argv else None
        values = values[:, comp] if comp is not None else np.linalg.norm(values, axis=1)
    pts = arrays["Points"]
    axes = (0, 1)
    if "--slice" in argv:
        axis_name, at = argv[argv.index("--slice") + 1].split("=")
        k = "xyz".index(axis_name.strip())
        axes = tuple(a for a in range(3) if a != k)
        coord = pts[:, k] * 1e3
        # one mean particle spacing, from the bounding box volume per particle
        spacing = (np.prod(np.ptp(pts, axis=0) * 1e3) / len(pts)) ** (1.0 / 3.0)
        keep = np.abs(coord - float(at)) <= spacing
        pts, values = pts[keep], values[keep]
    pts = pts[:, axes]
    span = np.ptp(pts[:, :2], axis=0) + 1e-30
    aspect = span[0] / span[1]
    size = (min(9.0, max(3.0, 6.0 * aspect) + 1.8), 6.0) if aspect < 1 else (9.0, min(6.0, max(3.0, 7.0 / aspect) + 0.8))
    fig, ax = plt.subplots(figsize=size)
    sc = ax.scatter(pts[:, 0] * 1e3, pts[:, 1] * 1e3, c=values, s=2, cmap="viridis", linewidths=0)
    fig.colorbar(sc, ax=ax, label=field)
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[axes[0]] + " (mm)")
    ax.set_ylabel("xyz"[axes[1]] + " (mm)")
    ax.set_title(argv[1].split("/")[-1])
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
