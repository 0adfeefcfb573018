"""Subdividing a mesh for displacement (04_bump): each triangle into k² triangles, every attribute interpolated.

A displacement moves vertices, so the detail it can show is the mesh's density: the scene gives k
(`[objects.material.bump] tessellation`). Each new vertex is (i·A + j·B + l·C)/k with i + j + l = k, in float64;
on a shared edge one weight is 0 and addition commutes, so the two triangles beside it compute bit-identical
points, uvs and normals there, and the displaced surface has no cracks (its vertices are not welded: each
triangle keeps its own, as the builders' seams do).
"""

from __future__ import annotations

import numpy as np

from .mesh import Mesh

MAX_FACTOR = 64


def _pattern(k: int) -> tuple[np.ndarray, np.ndarray]:
    """Barycentric weights (V, 3) of one subdivided triangle's vertices (integers i, j, l; i + j + l = k) and its
    k² triangles (T, 3) as indices into them, counter-clockwise as the parent (A, B, C)."""
    weights = [(k - j - l, j, l) for l in range(k + 1) for j in range(k + 1 - l)]
    index = {w: n for n, w in enumerate(weights)}
    triangles = []
    for l in range(k):
        for j in range(k - l):
            i = k - j - l
            triangles.append((index[(i, j, l)], index[(i - 1, j + 1, l)], index[(i - 1, j, l + 1)]))
            if j + l + 1 < k:  # the upside-down triangle of the cell
                triangles.append((index[(i - 1, j + 1, l)], index[(i - 2, j + 1, l + 1)], index[(i - 1, j, l + 1)]))
    return np.array(weights, dtype=np.float64), np.array(triangles, dtype=np.int64)


def _interpolate(values: np.ndarray, triangles: np.ndarray, weights: np.ndarray, k: int) -> np.ndarray:
    """(T·V, c): each triangle's corner values blended by the integer weights, divided by k at the end."""
    corners = values.astype(np.float64)[triangles]  # (T, 3, c)
    blended = (weights[None, :, 0, None] * corners[:, None, 0] + weights[None, :, 1, None] * corners[:, None, 1]
               + weights[None, :, 2, None] * corners[:, None, 2]) / k
    return blended.reshape(-1, values.shape[1])


def subdivide(mesh: Mesh, k: int) -> Mesh:
    """The mesh with each triangle cut into k² (k = 1: the mesh itself). New positions lie on the flat triangles
    (the shape's own `segments` give its curvature; this gives a displacement its vertices); normals are
    interpolated and renormalised, tangents interpolated as they are (a frame interpolated between two
    non-degenerate ones of one surface stays one)."""
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k <= MAX_FACTOR:
        raise ValueError(f"tessellation must be an integer in [1, {MAX_FACTOR}], got {k!r}")
    if k == 1:
        return mesh
    weights, pattern = _pattern(k)
    tris = mesh.indices.astype(np.int64)
    attributes = [_interpolate(a, tris, weights, k) for a in (mesh.positions, mesh.normals, mesh.uvs, mesh.tangents)]
    positions, normals, uvs, tangents = attributes
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)
    offsets = np.arange(len(tris))[:, None, None] * len(weights)
    indices = (pattern[None] + offsets).reshape(-1, 3)
    return Mesh(positions=positions.astype(np.float32), normals=normals.astype(np.float32),
                uvs=uvs.astype(np.float32), indices=indices.astype(np.uint32), tangents=tangents.astype(np.float32))

