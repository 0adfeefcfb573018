"""Triangles for a rectangular grid of vertices: every parametric surface here is such a grid."""

from __future__ import annotations

import numpy as np


def grid_triangles(cols: int, rows: int, *, flip: bool = False) -> np.ndarray:
    """Two triangles per cell of a (rows+1) x (cols+1) vertex grid stored row by row, as uint32 (M,3).

    The winding is counter-clockwise seen from the side that d/dcol x d/drow points to; a surface whose
    outward side is the other one passes flip=True, so every builder states its orientation in one word.
    """
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = (r * (cols + 1) + c).ravel()
    b, d = a + 1, a + cols + 1  # next along the row, next row
    e = d + 1
    tris = np.concatenate([np.stack([a, b, e], axis=1), np.stack([a, e, d], axis=1)])
    if flip:
        tris = tris[:, ::-1]
    return np.ascontiguousarray(tris, dtype=np.uint32)
