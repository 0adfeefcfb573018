"""Mesh builders (pure numpy, no GL): analytic primitives, the Utah teapot and an OBJ reader."""

from __future__ import annotations

from collections.abc import Callable

from ..errors import did_you_mean
from .mesh import Mesh
from .obj import load_obj
from .primitives import cube, cylinder, plane, torus, uv_sphere
from .teapot import teapot

BUILDERS: dict[str, Callable[..., Mesh]] = {
    "plane": plane,
    "cube": cube,
    "sphere": uv_sphere,
    "cylinder": cylinder,
    "torus": torus,
    "teapot": teapot,
}


def build(kind: str, **params: object) -> Mesh:
    """The mesh a scene names, e.g. build("sphere", segments=32): one lookup table for the scene loader."""
    builder = BUILDERS.get(kind)
    if builder is None:
        raise ValueError(f"unknown geometry {kind!r}{did_you_mean(str(kind), list(BUILDERS))}; "
                         f"allowed: {', '.join(BUILDERS)}")
    return builder(**params)


__all__ = ["BUILDERS", "Mesh", "build", "cube", "cylinder", "load_obj", "plane", "teapot", "torus", "uv_sphere"]
