"""Meshes the tests build themselves, with volumes and areas known by hand."""
import numpy as np


def box(lo, hi):
    """The box [lo, hi] as outward-wound vertices (8, 3) and triangles (12, 3)."""
    v = np.array([[hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1],
                   hi[2] if i & 4 else lo[2]] for i in range(8)], dtype=float)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return v, np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
