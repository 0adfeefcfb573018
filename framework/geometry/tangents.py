"""Tangent frames (P_u, P_v) = (∂P/∂u, ∂P/∂v) for bump mapping (04_bump), object space, per vertex.

Analytic shapes give theirs from their parameterisation (primitives.py, teapot.py); meshes without one (OBJ)
get theirs from their triangles (`from_triangles`, as MikkTSpace does: each triangle's P_u, P_v solved from its
edges and uv edges, summed per vertex, made tangent to the vertex normal). Either way, where the frame
degenerates (a pole, a zero-area or UV-less triangle, a vertex no triangle with a uv area reaches) `complete`
replaces it by the stated fallback, so the bump hook never sees P_u × P_v = 0.
"""

from __future__ import annotations

import numpy as np

# A frame is degenerate when |P_u × P_v| < DEGENERATE · |P_u| · |P_v| (sin of the angle between them), or when
# either is shorter than TINY times the other's length (or zero, or not finite).
DEGENERATE = 1e-4
TINY = 1e-6


def _norm(v: np.ndarray) -> np.ndarray:
    return np.linalg.norm(v, axis=-1, keepdims=True)


def _least_aligned_axis(normals: np.ndarray) -> np.ndarray:
    """Per row, the world axis least aligned with the normal (never parallel to it)."""
    axis = np.argmin(np.abs(normals), axis=-1)
    return np.eye(3)[axis]


def degenerate(normals: np.ndarray, pu: np.ndarray, pv: np.ndarray) -> np.ndarray:
    """(N,) bool: the rows whose frame `complete` replaces."""
    lu, lv = _norm(pu)[:, 0], _norm(pv)[:, 0]
    area = _norm(np.cross(pu, pv))[:, 0]
    with np.errstate(invalid="ignore", over="ignore"):
        ok = (np.isfinite(lu) & np.isfinite(lv) & (lu > TINY * lv) & (lv > TINY * lu)
              & (area >= DEGENERATE * lu * lv) & (lu > 0) & (lv > 0))
    return ~ok


def complete(normals: np.ndarray, pu: np.ndarray, pv: np.ndarray) -> np.ndarray:
    """(N, 6) float32 (P_u, P_v), degenerate rows replaced by the fallback frame.

    The fallback (the one place that states it): an orthogonal frame around the unit normal n, right-handed
    (P_u × P_v along n), both vectors as long as the longer of the two given ones (1 when both are 0):
    P_u along the given P_u projected onto the tangent plane where that projection is not tiny, else along the
    given P_v turned a quarter (P_v × n), else along the world axis least aligned with n projected likewise;
    P_v = n × P_u. So at a sphere's pole, where P_u = 0, P_u follows the meridian P_v turned: the frame of the
    neighbouring rows, up to the pinch the pole has anyway.
    """
    n = np.asarray(normals, dtype=np.float64)
    n = n / np.maximum(_norm(n), 1e-30)
    pu = np.asarray(pu, dtype=np.float64)
    pv = np.asarray(pv, dtype=np.float64)
    bad = degenerate(n, pu, pv)
    out_u, out_v = pu.copy(), pv.copy()
    if bad.any():
        nb, ub, vb = n[bad], np.nan_to_num(pu[bad]), np.nan_to_num(pv[bad])
        length = np.maximum(_norm(ub), _norm(vb))
        length = np.where(length > 0, length, 1.0)
        candidates = [ub, np.cross(vb, nb), _least_aligned_axis(nb)]
        direction = np.zeros_like(ub)
        chosen = np.zeros(len(ub), dtype=bool)
        for c in candidates:
            tangent = c - np.sum(c * nb, axis=-1, keepdims=True) * nb
            size = _norm(tangent)
            take = ~chosen & (size[:, 0] > TINY * np.maximum(_norm(c)[:, 0], 1e-30))
            direction[take] = tangent[take] / size[take]
            chosen |= take
        out_u[bad] = direction * length
        out_v[bad] = np.cross(nb, direction) * length
    return np.hstack([out_u, out_v]).astype(np.float32)


def _uv_derivatives(values: np.ndarray, uvs: np.ndarray, triangles: np.ndarray,
                    copies: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per vertex, (∂f/∂u, ∂f/∂v) of a per-vertex quantity f (positions, normals) interpolated linearly over the
    triangles: each triangle's solved from its f edges and uv edges, averaged over the vertex's triangles weighted by
    their uv area (0 where none with a uv area reaches). `copies` (vertex → group) pools the triangles of vertices
    that are one point of the surface (unwelded copies); default: each vertex alone.

    With e1 = f1 − f0, e2 = f2 − f0 and uv edges (Δu1, Δv1), (Δu2, Δv2): e1 = f_u Δu1 + f_v Δv1 and
    e2 = f_u Δu2 + f_v Δv2, so with D = Δu1 Δv2 − Δu2 Δv1, f_u = (e1 Δv2 − e2 Δv1)/D and f_v = (e2 Δu1 − e1 Δu2)/D.
    Triangles with |D| tiny (no uv area: UV-less, or degenerate in uv) add nothing."""
    f = np.asarray(values, dtype=np.float64)
    t = np.asarray(triangles, dtype=np.int64)
    uv = np.asarray(uvs, dtype=np.float64)
    group = np.arange(len(f)) if copies is None else copies
    e1, e2 = f[t[:, 1]] - f[t[:, 0]], f[t[:, 2]] - f[t[:, 0]]
    d1, d2 = uv[t[:, 1]] - uv[t[:, 0]], uv[t[:, 2]] - uv[t[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    scale = np.maximum(np.abs(d1).max(axis=1), np.abs(d2).max(axis=1)) ** 2
    usable = np.abs(det) > 1e-12 * np.maximum(scale, 1e-300)
    inv = np.where(usable, 1.0 / np.where(usable, det, 1.0), 0.0)[:, None]
    weight = np.abs(det)[:, None] * usable[:, None]
    face_u = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * inv * weight
    face_v = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * inv * weight
    groups = int(group.max()) + 1 if len(group) else 0
    corner = group[t].ravel()  # each triangle's three vertices' groups; bincount sums per group (np.add.at is slow)

    def summed(per_face: np.ndarray) -> np.ndarray:
        per_corner = np.repeat(per_face, 3, axis=0)
        return np.stack([np.bincount(corner, per_corner[:, c], groups) for c in range(per_face.shape[1])], -1)

    fu, fv, total = summed(face_u), summed(face_v), summed(weight)
    total = np.where(total > 0, total, 1.0)
    return (fu / total)[group], (fv / total)[group]


def _tangent(v: np.ndarray, unit: np.ndarray) -> np.ndarray:
    """v without its component along the unit normal (Gram-Schmidt)."""
    return v - np.sum(v * unit, axis=-1, keepdims=True) * unit


def from_triangles(positions: np.ndarray, normals: np.ndarray, uvs: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(N, 6) float32 per-vertex (P_u, P_v) from a mesh's triangles, MikkTSpace-like: each triangle's frame solved
    from its edges and uv edges (`_uv_derivatives` of the positions), averaged per vertex weighted by the uv area
    (a big triangle in uv says more about the mapping), then each vector loses its component along the vertex
    normal (the two are not made orthogonal to each other: a sheared mapping has a sheared frame, and the bump
    formula wants it so). The vertices no triangle with a uv area reaches, and frames that cancel out, get
    `complete`'s fallback.
    """
    n = np.asarray(normals, dtype=np.float64)
    unit = n / np.maximum(_norm(n), 1e-30)
    pu, pv = _uv_derivatives(positions, uvs, triangles)
    return complete(unit, _tangent(pu, unit), _tangent(pv, unit))


def normal_derivatives(positions: np.ndarray, normals: np.ndarray, uvs: np.ndarray,
                       triangles: np.ndarray) -> np.ndarray:
    """(N, 6) float32 per-vertex (N_u, N_v) = (∂N/∂u, ∂N/∂v) of the mesh's interpolated unit normal, for a
    displacement's neighbours (framework/features/bump/displace_vertex.glsl): `_uv_derivatives` of the normals over
    the triangles of every copy of the vertex (same position and uv bits: the builders' seams and subdivide's
    triangles keep their own copies), made tangent (a unit vector's derivative is perpendicular to it). Zero where
    no triangle with a uv area reaches: there the neighbours keep the vertex's own normal."""
    n = np.asarray(normals, dtype=np.float64)
    unit = n / np.maximum(_norm(n), 1e-30)
    key = np.hstack([np.asarray(positions, np.float32), np.asarray(uvs, np.float32)]) + np.float32(0.0)  # -0 → +0
    _, copies = np.unique(key.view(np.dtype((np.void, key.itemsize * 5))).ravel(), return_inverse=True)
    nu, nv = _uv_derivatives(unit, uvs, triangles, copies.ravel())
    return np.hstack([_tangent(nu, unit), _tangent(nv, unit)]).astype(np.float32)
