"""The capture's six cameras: one per cube face, at the reflective object's centre, with a 90° field of view,
oriented so that the face's framebuffer is the face's texture as GL reads a cube map (GL 4.6 §8.13, table 8.19):
the framebuffer's x runs along the face's s_c, its y (row 0 at the bottom) along t_c. Pure functions."""

from __future__ import annotations

import numpy as np

# Per face (GL's order +X, −X, +Y, −Y, +Z, −Z): the viewing direction, and the world directions of s_c and t_c.
# These are the cube map's conventions, which the capture must follow for GL's samplerCube (and the student's
# cube_face_uv) to find each direction where the camera put it.
FACE_AXES = (
    ((1, 0, 0), (0, 0, -1), (0, -1, 0)),
    ((-1, 0, 0), (0, 0, 1), (0, -1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, -1, 0), (1, 0, 0), (0, 0, -1)),
    ((0, 0, 1), (1, 0, 0), (0, -1, 0)),
    ((0, 0, -1), (-1, 0, 0), (0, -1, 0)),
)


def face_rotation(face: int) -> np.ndarray:
    """3×3 world → view rotation of face `face`'s camera: rows s_c, t_c, and the backward direction (GL's view
    space looks down −z)."""
    forward, right, up = (np.asarray(v, dtype=np.float64) for v in FACE_AXES[face])
    return np.stack([right, up, -forward])


def perspective_90(near: float, far: float) -> np.ndarray:
    """GL's perspective projection with a 90° field of view and a square aspect (column vectors)."""
    return np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1.0, 0]])


def face_view_projection(face: int, centre, near: float, far: float) -> np.ndarray:
    """4×4 world → clip matrix of face `face`'s camera at `centre`."""
    view = np.eye(4)
    rot = face_rotation(face)
    view[:3, :3] = rot
    view[:3, 3] = -rot @ np.asarray(centre, dtype=np.float64)
    return perspective_90(near, far) @ view
