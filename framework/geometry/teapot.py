"""The Utah teapot, tessellated from Newell's Bézier patches with exact (analytic) normals.

Output frame: z up, spout towards +x, handle towards -x, symmetric about y = 0, standing on z = 0;
the bounding box is about x in [-3, 3.43], y in [-2, 2], z in [0, 3.15]. The patches are not welded, so the
mesh has seams between patches (and, as in the original, openings at the lid, spout tip and where spout
and handle meet the body). uv is each patch's own (u, v) in [0,1]: 32 overlapping squares, which is why the
scenes texture the teapot through cylindrical or spherical projection instead.
"""

from __future__ import annotations

import numpy as np

from .grid import grid_triangles
from .mesh import Mesh
from .tangents import complete
from .teapot_data import PATCHES, VERTICES

# Where d/du x d/dv vanishes (the lid's knob apex and the bottom's centre collapse a whole patch edge to one
# point), the normal is taken this far inside the patch instead: the surface is smooth there, so the limit
# normal is the same.
_NUDGE = 1e-3


def _bernstein(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein basis (len(t), 4) and its derivative, the weights of the 4 control points."""
    t = t[:, None]
    s = 1 - t
    basis = np.hstack([s**3, 3 * t * s**2, 3 * t**2 * s, t**3])
    derivative = np.hstack([-3 * s**2, 3 * s**2 - 6 * t * s, 6 * t * s - 3 * t**2, 3 * t**2])
    return basis, derivative


def _patch_frame(control: np.ndarray, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, ...]:
    """Positions, unnormalised normals d/du x d/dv and the tangents d/du, d/dv on the grid u x v of one patch
    (control is 4x4x3, rows along v); results are (len(v), len(u), 3)."""
    bu, du = _bernstein(u)
    bv, dv = _bernstein(v)
    position = np.einsum("vi,uj,ijk->vuk", bv, bu, control)
    tangent_u = np.einsum("vi,uj,ijk->vuk", bv, du, control)
    tangent_v = np.einsum("vi,uj,ijk->vuk", dv, bu, control)
    return position, np.cross(tangent_u, tangent_v), tangent_u, tangent_v


def teapot(resolution: int = 8) -> Mesh:
    """The 32-patch teapot, each patch cut into resolution x resolution quads ((resolution+1)^2 vertices).

    In Newell's data d/du x d/dv points out of the teapot on every patch (on the body u runs clockwise
    seen from +z and v downwards), so it is used as is; the tests check that the result faces outwards.
    """
    if isinstance(resolution, bool) or not isinstance(resolution, (int, np.integer)) or resolution < 1:
        raise ValueError(f"resolution must be an integer >= 1, got {resolution!r}")
    points = np.array(VERTICES, dtype=np.float64)
    t = np.linspace(0.0, 1.0, resolution + 1)
    inside = 0.5 + (t - 0.5) * (1 - 2 * _NUDGE)
    uv = np.stack(np.meshgrid(t, t, indexing="xy"), axis=-1)  # uv[row, col] = (u, v)
    cell = grid_triangles(resolution, resolution)
    positions, normals, uvs, indices, tangents = [], [], [], [], []
    for number, patch in enumerate(PATCHES):
        control = points[np.array(patch) - 1].reshape(4, 4, 3)
        position, normal, tangent_u, tangent_v = _patch_frame(control, t, t)
        _, nudged, _, _ = _patch_frame(control, inside, inside)
        normal = np.where(np.linalg.norm(normal, axis=-1, keepdims=True) > 1e-9, normal, nudged).reshape(-1, 3)
        normal = normal / np.linalg.norm(normal, axis=-1, keepdims=True)
        positions.append(position.reshape(-1, 3))
        normals.append(normal)
        tangents.append(complete(normal, tangent_u.reshape(-1, 3), tangent_v.reshape(-1, 3)))  # the collapsed edges
        uvs.append(uv.reshape(-1, 2))
        indices.append(cell + number * (resolution + 1) ** 2)
    return Mesh(
        positions=np.concatenate(positions).astype(np.float32),
        normals=np.concatenate(normals).astype(np.float32),
        uvs=np.concatenate(uvs).astype(np.float32),
        indices=np.concatenate(indices).astype(np.uint32),
        tangents=np.concatenate(tangents),
    )
