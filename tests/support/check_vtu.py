#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Reads a .vtu written by shatter with the plot scripts' reader (meshio) and compares every array
named in a JSON file of expected values (flat lists) exactly, after the writer's cast to Float32.

usage: check_vtu.py FRAME.vtu EXPECTED.json     (exit 0: all equal; 1: a difference, printed)
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot_frame import read_vtu  # noqa: E402


def main(argv):
    arrays = read_vtu(argv[1])
    expected = json.load(open(argv[2]))
    bad = 0
    for name, values in expected.items():
        if name not in arrays:
            print(f"missing array {name}", file=sys.stderr)
            bad += 1
            continue
        got = np.asarray(arrays[name]).ravel()
        want = np.asarray(values, dtype=got.dtype)
        if got.shape != want.shape or not np.array_equal(got, want):
            print(f"{name}: read {got.tolist()}, expected {want.tolist()}", file=sys.stderr)
            bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
