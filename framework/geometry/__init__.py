"""Mesh builders (pure numpy, no GL): analytic primitives, the Utah teapot and an OBJ reader."""

from __future__ import annotations

import inspect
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

# A scene's meshes, all together, hold at most this many vertices: 32 bytes each interleaved, about 150 with the
# builders' float64 intermediates, the Mesh kept for re-use and the GPU's copy; so about 150 MB at most.
MAX_VERTICES = 1_000_000

# Each builder's vertex count from its (complete) arguments: known before anything is allocated.
_VERTEX_COUNTS: dict[str, Callable[[dict], int]] = {
    "plane": lambda a: (a["segments"] + 1) ** 2,
    "cube": lambda a: 24,
    "sphere": lambda a: (a["segments"] + 1) * (a["rings"] + 1),
    "cylinder": lambda a: 2 * (a["segments"] + 1) * (2 if a["caps"] else 1),  # a cap: a centre and a ring
    "torus": lambda a: (a["segments"] + 1) * (a["rings"] + 1),
    "teapot": lambda a: 32 * (a["resolution"] + 1) ** 2,
}


def _builder(kind: str) -> Callable[..., Mesh]:
    builder = BUILDERS.get(kind)
    if builder is None:
        raise ValueError(f"unknown geometry {kind!r}{did_you_mean(str(kind), list(BUILDERS))}; "
                         f"allowed: {', '.join(BUILDERS)}")
    return builder


def vertex_count(kind: str, **params: object) -> int:
    """How many vertices build(kind, **params) makes (the builder's defaults fill what params leave out)."""
    bound = inspect.signature(_builder(kind)).bind(**params)
    bound.apply_defaults()
    return _VERTEX_COUNTS[kind](bound.arguments)


def build(kind: str, **params: object) -> Mesh:
    """The mesh a scene names, e.g. build("sphere", segments=32): one lookup table for the scene loader.
    Refuses a mesh of more than MAX_VERTICES before allocating it."""
    count = vertex_count(kind, **params)
    if count > MAX_VERTICES:
        raise ValueError(f"{kind} with {params} has {count:,} vertices; at most {MAX_VERTICES:,}")
    return _builder(kind)(**params)


__all__ = ["BUILDERS", "MAX_VERTICES", "Mesh", "build", "cube", "cylinder", "load_obj", "plane", "teapot", "torus",
           "uv_sphere", "vertex_count"]
