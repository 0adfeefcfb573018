"""Camera and object matrices, pure functions. Column-vector convention (p' = M·p), as GLSL multiplies.

pyrr builds its matrices for row vectors (p' = p·M); they are transposed once here, so the rest of texgl
reads like the math.
"""

from __future__ import annotations

import numpy as np
from pyrr import matrix44

from framework.scene.schema import Camera, Transform


def _look_at(camera: Camera) -> np.ndarray:
    """pyrr's world → view matrix (row vectors) of a look-at camera."""
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (camera.eye, camera.target, camera.up))
    if np.linalg.norm(np.cross(target - eye, up)) < 1e-9 * np.linalg.norm(target - eye) * np.linalg.norm(up):
        up = np.array([0.0, 1.0, 0.0]) if abs(up[2]) > abs(up[1]) else np.array([0.0, 0.0, 1.0])  # up ∥ view
    return matrix44.create_look_at(eye, target, up, dtype=np.float64)


def view_rotation(camera: Camera) -> np.ndarray:
    """The 3×3 world → eye rotation of a look-at camera (column vectors)."""
    return _look_at(camera)[:3, :3].T


def view_projection(camera: Camera, aspect: float) -> np.ndarray:
    """The 4×4 world → clip matrix for a look-at camera."""
    view = _look_at(camera)
    if camera.kind == "orthographic":
        h = camera.height / 2
        proj = matrix44.create_orthogonal_projection(-h * aspect, h * aspect, -h, h, camera.near, camera.far,
                                                     dtype=np.float64)
    else:
        proj = matrix44.create_perspective_projection(camera.fov, aspect, camera.near, camera.far, dtype=np.float64)
    return (view @ proj).T


def model_matrix(t: Transform) -> np.ndarray:
    """translate · Rz · Ry · Rx · scale: scale first, then rotate about x, y, z, then move."""
    ax, ay, az = np.radians(t.rotate)
    cx, sx, cy, sy, cz, sz = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay), np.cos(az), np.sin(az)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    m = np.eye(4)
    m[:3, :3] = rz @ ry @ rx @ np.diag(t.scale)
    m[:3, 3] = t.translate
    return m


def normal_matrix(model: np.ndarray) -> np.ndarray:
    """Inverse transpose of the 3×3 part: keeps normals perpendicular under non-uniform scale."""
    return np.linalg.inv(model[:3, :3]).T


def gl_bytes(m: np.ndarray) -> bytes:
    """A matrix as GL reads a uniform: float32, column-major."""
    return np.ascontiguousarray(m.T, dtype=np.float32).tobytes()
