"""The triangle mesh every shape becomes before it reaches the GPU."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .tangents import normal_derivatives


@dataclass(frozen=True)
class Mesh:
    """An indexed triangle mesh in object space.

    positions (N,3), normals (N,3) unit length, uvs (N,2) float32; indices (M,3) uint32, counter-clockwise
    seen from outside. uvs are the shape's own parameterisation (u around, v up), in [0,1] for primitives.
    tangents (N,6) float32: the tangent frame (P_u, P_v) = (∂P/∂u, ∂P/∂v) per vertex, object space, never
    degenerate (framework/geometry/tangents.py says how each shape gets it and what replaces a degenerate one).
    """

    positions: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray
    indices: np.ndarray
    tangents: np.ndarray

    def __post_init__(self) -> None:
        n = len(self.positions)
        for name, width in (("positions", 3), ("normals", 3), ("uvs", 2), ("tangents", 6)):
            arr = getattr(self, name)
            if arr.shape != (n, width) or arr.dtype != np.float32:
                raise ValueError(f"Mesh.{name}: expected float32 ({n},{width}), got {arr.dtype} {arr.shape}")
        if self.indices.ndim != 2 or self.indices.shape[1] != 3 or self.indices.dtype != np.uint32:
            raise ValueError(f"Mesh.indices: expected uint32 (M,3), got {self.indices.dtype} {self.indices.shape}")
        if self.indices.size and int(self.indices.max()) >= n:
            raise ValueError(f"Mesh.indices: index {int(self.indices.max())} out of range for {n} vertices")

    def interleaved(self, attributes: tuple[str, ...] = ()) -> np.ndarray:
        """Vertex data as one float32 array, position | normal | uv, then each of `attributes`, per vertex (the
        shaders' layout, gpu/resources.py's `vertex_layout`)."""
        columns = [self.positions, self.normals, self.uvs] + [self.attribute(a) for a in attributes]
        return np.hstack(columns).astype(np.float32, copy=False)

    def attribute(self, name: str) -> np.ndarray:
        """An extra per-vertex attribute by name: (N, k) float32 ("tangents": P_u | P_v, (N, 6);
        "normal_derivatives": N_u | N_v, (N, 6), computed from the triangles when asked for)."""
        if name == "tangents":
            return self.tangents
        if name == "normal_derivatives":
            return normal_derivatives(self.positions, self.normals, self.uvs, self.indices)
        raise ValueError(f"Mesh has no vertex attribute {name!r}; allowed: tangents, normal_derivatives")
