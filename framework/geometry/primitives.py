"""The analytic shapes of the course slides, as meshes whose uvs follow the slides' formulas exactly.

Conventions shared by every builder: z is the pole/axis direction, u runs around the axis counter-clockwise
seen from +z (u = phi / 2pi), and the seam column is duplicated (u = 0 and u = 1 are separate vertices) so
texture coordinates never jump from 1 back to 0 inside one triangle.
"""

from __future__ import annotations

import math

import numpy as np

from .grid import grid_triangles
from .mesh import Mesh
from .tangents import complete


def _check_count(name: str, value: int, minimum: int) -> None:
    """Reject segment counts that would give no surface (or a flat one) before any arithmetic happens."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")


def _check_length(name: str, value: float) -> None:
    """Reject sizes that would collapse the shape or turn it inside out."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive number, got {value!r}")


def _mesh(positions: np.ndarray, normals: np.ndarray, uvs: np.ndarray, indices: np.ndarray,
          tangent_u: np.ndarray, tangent_v: np.ndarray) -> Mesh:
    """Flatten (..., k) grids into a Mesh with the dtypes the GPU upload expects; the analytic tangents
    ∂P/∂u, ∂P/∂v go through tangents.complete (its fallback where they degenerate: the poles)."""
    frame = [np.broadcast_to(t, normals.shape).reshape(-1, 3) for t in (tangent_u, tangent_v)]
    normals = normals.reshape(-1, 3)
    return Mesh(
        positions=np.ascontiguousarray(positions.reshape(-1, 3), dtype=np.float32),
        normals=np.ascontiguousarray(normals, dtype=np.float32),
        uvs=np.ascontiguousarray(uvs.reshape(-1, 2), dtype=np.float32),
        indices=np.ascontiguousarray(indices, dtype=np.uint32),
        tangents=complete(normals, *frame),
    )


def plane(size: float = 2.0, segments: int = 1) -> Mesh:
    """A square of side `size` in the x-y plane at z = 0, facing +z; u along +x, v along +y, both in [0,1].

    `segments` > 1 subdivides it, which matters only for per-vertex effects (e.g. a vertex-shader warp).
    """
    _check_length("size", size)
    _check_count("segments", segments, 1)
    t = np.linspace(0.0, 1.0, segments + 1)
    v, u = np.meshgrid(t, t, indexing="ij")
    positions = np.stack([(u - 0.5) * size, (v - 0.5) * size, np.zeros_like(u)], axis=-1)
    normals = np.broadcast_to([0.0, 0.0, 1.0], positions.shape)
    return _mesh(positions, normals, np.stack([u, v], axis=-1), grid_triangles(segments, segments),
                 np.array([size, 0.0, 0.0]), np.array([0.0, size, 0.0]))


# Each cube face as (normal, s, t): s x t = normal, u runs along s and v along t. Side faces have v up (+z).
_CUBE_FACES = (
    ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ((-1, 0, 0), (0, -1, 0), (0, 0, 1)),
    ((0, 1, 0), (-1, 0, 0), (0, 0, 1)),
    ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    ((0, 0, -1), (1, 0, 0), (0, -1, 0)),
)


def cube(size: float = 2.0) -> Mesh:
    """An axis-aligned cube of side `size` centred at the origin: 24 vertices so each face has its own
    normal and its own full [0,1] uv square (a shared corner cannot carry three normals)."""
    _check_length("size", size)
    corners = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)
    positions, normals, uvs, indices, tangent_u, tangent_v = [], [], [], [], [], []
    for face, (n, s, t) in enumerate(_CUBE_FACES):
        n, s, t = (np.array(a, dtype=np.float64) for a in (n, s, t))
        positions.append(size / 2 * (n + np.outer(2 * corners[:, 0] - 1, s) + np.outer(2 * corners[:, 1] - 1, t)))
        normals.append(np.tile(n, (4, 1)))
        uvs.append(corners)
        indices.append(4 * face + np.array([[0, 1, 2], [0, 2, 3]]))
        tangent_u.append(np.tile(size * s, (4, 1)))  # u runs the face's side along s
        tangent_v.append(np.tile(size * t, (4, 1)))
    return _mesh(*(np.concatenate(c) for c in (positions, normals, uvs, indices, tangent_u, tangent_v)))


def uv_sphere(radius: float = 1.0, segments: int = 64, rings: int = 32) -> Mesh:
    """The slides' sphere: x = r sin(theta) cos(phi), y = r sin(theta) sin(phi), z = r cos(theta), with
    u = phi / 2pi and v = 1 - theta / pi: v = 1 at the north pole (z = +r), so an image stands upright (GL's
    t = 0 is the image's bottom row). The slides' v = theta / pi, from the north pole, is 01_mapping's sphere_uv.

    Each pole is a row of `segments` + 1 coincident vertices, one per u, so each pole triangle gets its own u;
    that is exactly the pinching the chapter shows. Those rows make one zero-area triangle per pole cell.
    """
    _check_length("radius", radius)
    _check_count("segments", segments, 3)
    _check_count("rings", rings, 2)
    v, u = np.meshgrid(np.linspace(0.0, 1.0, rings + 1), np.linspace(0.0, 1.0, segments + 1), indexing="ij")
    theta, phi = np.pi * v, 2 * np.pi * u
    normals = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1)
    # ∂P/∂u = 2π ∂P/∂φ; the mesh's v is 1 − θ/π, so ∂P/∂v = −π ∂P/∂θ (towards the north pole). P_u vanishes at the
    # poles: the fallback frame there (tangents.complete).
    tangent_u = 2 * np.pi * radius * np.stack([-np.sin(theta) * np.sin(phi), np.sin(theta) * np.cos(phi),
                                               np.zeros_like(phi)], axis=-1)
    tangent_v = -np.pi * radius * np.stack([np.cos(theta) * np.cos(phi), np.cos(theta) * np.sin(phi), -np.sin(theta)],
                                           axis=-1)
    # d/dphi x d/dtheta points inward, hence flip.
    return _mesh(radius * normals, normals, np.stack([u, 1.0 - v], axis=-1), grid_triangles(segments, rings, flip=True),
                 tangent_u, tangent_v)


def _cap(radius: float, z: float, segments: int, first: int) -> tuple[np.ndarray, ...]:
    """A disc at height z facing sign(z), as a fan around a centre vertex; uv is the planar projection
    u = (x/r + 1)/2, v = (y/r + 1)/2. `first` is the index of the disc's first vertex in the whole mesh."""
    phi = np.linspace(0.0, 2 * np.pi, segments + 1)[:-1]
    ring = np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    xy = np.vstack([[0.0, 0.0], ring])
    positions = np.column_stack([radius * xy, np.full(len(xy), z)])
    normals = np.tile([0.0, 0.0, np.sign(z)], (len(xy), 1))
    i = np.arange(segments)
    fan = np.stack([np.zeros(segments, dtype=int), 1 + i, 1 + (i + 1) % segments], axis=1)
    if z < 0:
        fan = fan[:, ::-1]
    # ∂P/∂u = (2r, 0, 0), ∂P/∂v = (0, 2r, 0): left-handed on the bottom cap (P_u × P_v = +z, the normal −z)
    tangent_u = np.tile([2 * radius, 0.0, 0.0], (len(xy), 1))
    tangent_v = np.tile([0.0, 2 * radius, 0.0], (len(xy), 1))
    return positions, normals, (xy + 1) / 2, fan + first, tangent_u, tangent_v


def cylinder(radius: float = 1.0, height: float = 2.0, segments: int = 64, caps: bool = True) -> Mesh:
    """The slides' cylinder about the z axis from z = -height/2 to +height/2: x = r cos(theta),
    y = r sin(theta), with u = theta / 2pi and v = (z + height/2) / height (v = (z+1)/2 for height 2).

    The caps (optional) are separate discs with their own +-z normals and planar uv, so the side's
    smooth normals do not bend around the rim.
    """
    _check_length("radius", radius)
    _check_length("height", height)
    _check_count("segments", segments, 3)
    v, u = np.meshgrid([0.0, 1.0], np.linspace(0.0, 1.0, segments + 1), indexing="ij")
    theta = 2 * np.pi * u
    normals = np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], axis=-1)
    positions = np.stack([radius * normals[..., 0], radius * normals[..., 1], (v - 0.5) * height], axis=-1)
    tangent_u = 2 * np.pi * radius * np.stack([-normals[..., 1], normals[..., 0], np.zeros_like(theta)], axis=-1)
    tangent_v = np.broadcast_to([0.0, 0.0, height], positions.shape)
    parts = [(positions.reshape(-1, 3), normals.reshape(-1, 3), np.stack([u, v], axis=-1).reshape(-1, 2),
              grid_triangles(segments, 1), tangent_u.reshape(-1, 3), tangent_v.reshape(-1, 3))]
    if caps:
        side_count = positions.shape[0] * positions.shape[1]
        parts.append(_cap(radius, height / 2, segments, side_count))
        parts.append(_cap(radius, -height / 2, segments, side_count + segments + 1))
    return _mesh(*(np.concatenate(column) for column in zip(*parts)))


def torus(major: float = 1.0, minor: float = 0.35, segments: int = 64, rings: int = 32) -> Mesh:
    """A ring torus about the z axis: phi goes around the axis (`segments` steps, u = phi / 2pi), psi
    around the tube (`rings` steps, v = psi / 2pi, v = 0 on the outer equator, rising towards +z).

    x = (R + r cos psi) cos phi, y = (R + r cos psi) sin phi, z = r sin psi; both seams are duplicated.
    """
    _check_length("major", major)
    _check_length("minor", minor)
    if minor >= major:
        raise ValueError(f"minor ({minor!r}) must be smaller than major ({major!r}), or the torus self-intersects")
    _check_count("segments", segments, 3)
    _check_count("rings", rings, 3)
    v, u = np.meshgrid(np.linspace(0.0, 1.0, rings + 1), np.linspace(0.0, 1.0, segments + 1), indexing="ij")
    phi, psi = 2 * np.pi * u, 2 * np.pi * v
    normals = np.stack([np.cos(psi) * np.cos(phi), np.cos(psi) * np.sin(phi), np.sin(psi)], axis=-1)
    ring_radius = major + minor * np.cos(psi)
    positions = np.stack([ring_radius * np.cos(phi), ring_radius * np.sin(phi), minor * np.sin(psi)], axis=-1)
    tangent_u = 2 * np.pi * ring_radius[..., None] * np.stack([-np.sin(phi), np.cos(phi), np.zeros_like(phi)], axis=-1)
    tangent_v = 2 * np.pi * minor * np.stack([-np.sin(psi) * np.cos(phi), -np.sin(psi) * np.sin(phi), np.cos(psi)],
                                             axis=-1)
    return _mesh(positions, normals, np.stack([u, v], axis=-1), grid_triangles(segments, rings), tangent_u, tangent_v)
