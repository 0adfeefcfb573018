"""The `params` of every shape and every procedural texture: each parameter's kind, and the checks that
involve several parameters, so the loader refuses what the builders would refuse before anything is built.

Names and defaults are the builders' keyword arguments (a test keeps the two in step); the limits are here.
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from typing import Callable

from framework.geometry import BUILDERS, MAX_VERTICES
from framework.scene.values import Boolean, Integer, Kind, Number, Vector
from framework.textures.procedural import MAX_SIZE, PROCEDURAL, noise_problem, uv_grid_problem

# A check across parameters: given all of them (defaults filled in), the key to blame and why, or None.
Check = Callable[[dict[str, object]], tuple[str, str] | None]


@dataclass(frozen=True)
class Params:
    kinds: dict[str, Kind]
    builder: Callable | None = None  # whose signature gives the defaults (obj has none: its file is the shape)
    checks: tuple[Check, ...] = ()

    def complete(self, given: dict[str, object]) -> dict[str, object]:
        """The builder's defaults, overridden by what the scene gives."""
        if self.builder is None:
            return dict(given)
        defaults = {name: p.default for name, p in inspect.signature(self.builder).parameters.items()}
        return defaults | given


def _at_most(key: str, other: str) -> Check:
    def check(p: dict[str, object]) -> tuple[str, str] | None:
        return None if p[key] <= p[other] else (key, f"{p[key]!r}: must be at most {other} ({p[other]!r})")
    return check


def _smaller(key: str, other: str) -> Check:
    def check(p: dict[str, object]) -> tuple[str, str] | None:
        return None if p[key] < p[other] else (key, f"{p[key]!r}: must be smaller than {other} ({p[other]!r})")
    return check


def _labels_fit(p: dict[str, object]) -> tuple[str, str] | None:
    problem = uv_grid_problem(p["size"], p["cells"])
    return ("cells", problem) if problem else None


def _noise_fits(p: dict[str, object]) -> tuple[str, str] | None:
    problem = noise_problem(p["size"], p["cells"], p["octaves"])
    return ("cells", problem) if problem else None


LENGTH = Number(0, low_open=True)  # world units; the vertex cap, not this, bounds memory


def _count(low: int) -> Integer:
    """Segments, rings, resolution: the scene's vertex cap (MAX_VERTICES) bounds their product too."""
    return Integer(low, MAX_VERTICES, f" (a scene has at most {MAX_VERTICES:,} vertices)")


SHAPE_PARAMS: dict[str, Params] = {
    "plane": Params({"size": LENGTH, "segments": _count(1)}, BUILDERS["plane"]),
    "cube": Params({"size": LENGTH}, BUILDERS["cube"]),
    "sphere": Params({"radius": LENGTH, "segments": _count(3), "rings": _count(2)}, BUILDERS["sphere"]),
    "cylinder": Params({"radius": LENGTH, "height": LENGTH, "segments": _count(3), "caps": Boolean()},
                       BUILDERS["cylinder"]),
    "torus": Params({"major": LENGTH, "minor": LENGTH, "segments": _count(3), "rings": _count(3)},
                    BUILDERS["torus"], (_smaller("minor", "major"),)),  # else the tube crosses the axis
    "teapot": Params({"resolution": _count(1)}, BUILDERS["teapot"]),
    "obj": Params({}),
}

# pixels per side: the textures' memory bound (framework/textures/limits.py)
TEXTURE_SIZE = Integer(1, MAX_SIZE, f" ({MAX_SIZE}² float32 RGBA texels are {MAX_SIZE ** 2 * 16 >> 20} MiB)")
UNIT_COLOUR = Vector(3, Number(0, 1))  # linear RGB in [0, 1]

PROCEDURAL_PARAMS: dict[str, Params] = {
    "checker": Params({"size": TEXTURE_SIZE, "squares": Integer(1, MAX_SIZE), "colour_a": UNIT_COLOUR,
                       "colour_b": UNIT_COLOUR}, PROCEDURAL["checker"], (_at_most("squares", "size"),)),
    "uv_grid": Params({"size": TEXTURE_SIZE, "cells": Integer(1, 26)}, PROCEDURAL["uv_grid"], (_labels_fit,)),
    "zone_plate": Params({"size": TEXTURE_SIZE, "k": Number(0, low_open=True)}, PROCEDURAL["zone_plate"]),
    "bricks": Params({"size": TEXTURE_SIZE, "rows": Integer(1, MAX_SIZE), "cols": Integer(1, MAX_SIZE),
                      "mortar": Number(0, 1, high_open=True), "brick": UNIT_COLOUR, "mortar_colour": UNIT_COLOUR},
                     PROCEDURAL["bricks"], (_at_most("rows", "size"), _at_most("cols", "size"))),
    "mip_debug": Params({"size": TEXTURE_SIZE}, PROCEDURAL["mip_debug"]),
    # 04_bump's height fields
    "bumps": Params({"size": TEXTURE_SIZE, "count": Integer(1, MAX_SIZE)}, PROCEDURAL["bumps"],
                    (_at_most("count", "size"),)),
    "ridges": Params({"size": TEXTURE_SIZE, "count": Integer(1, MAX_SIZE)}, PROCEDURAL["ridges"],
                     (_at_most("count", "size"),)),
    "mortar": Params({"size": TEXTURE_SIZE, "rows": Integer(1, MAX_SIZE), "cols": Integer(1, MAX_SIZE),
                      "width": Number(0, 0.5, low_open=True, high_open=True)}, PROCEDURAL["mortar"],
                     (_at_most("rows", "size"), _at_most("cols", "size"))),
    "noise": Params({"size": TEXTURE_SIZE, "cells": Integer(1, MAX_SIZE), "octaves": Integer(1, 8),
                     "seed": Integer(0, 2**31 - 1)}, PROCEDURAL["noise"], (_noise_fits,)),
}
