"""The solid texture (07_solid): the albedo as a function of the object-space point, a procedure on the
framework's noise or a 3D table, through the student's hooks (solutions/07_solid/solid.glsl). Defines
`TEXGL_ALBEDO` (solid_albedo.glsl); binds the scene's parameters as solid_support.glsl's uniforms and the volume
as a 3D texture (a 1×1×1 one when the procedure reads none: a sampler3D must not share a unit with a 2D sampler)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from framework.errors import TexglError
from framework.features.base import Feature, Part
from framework.features.solid.volume import read_volume
from framework.hookspec import WRAP_MODES
from framework.scene.schema import SOLID_PROCEDURES, Object, Scene, Solid

if TYPE_CHECKING:
    import moderngl

    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan

SOLID_HOOKS = "07_solid/solid.glsl"


@dataclass(frozen=True)
class SolidDraw:
    """One draw's solid texture: the scene's table, and where it came from (for errors; not compared)."""

    solid: Solid
    where: str = field(compare=False)


def _uniforms(solid: Solid) -> dict[str, object]:
    return {"u_solid_procedure": SOLID_PROCEDURES.index(solid.procedure), "u_solid_scale": solid.scale,
            "u_solid_octaves": solid.octaves, "u_solid_frequency": solid.frequency,
            "u_solid_amplitude": solid.amplitude, "u_solid_colour_a": solid.colour_a,
            "u_solid_colour_b": solid.colour_b, "u_solid_wrap": WRAP_MODES[solid.wrap]}


def upload_volume(gl: moderngl.Context, volume: np.ndarray) -> moderngl.Texture3D:
    """A (D, H, W, 4) float32 volume as an RGBA32F 3D texture (texelFetch reads it; NEAREST for texture())."""
    import moderngl

    d, h, w = volume.shape[:3]
    tex = gl.texture3d((w, h, d), 4, np.ascontiguousarray(volume, dtype=np.float32).tobytes(), dtype="f4")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return tex


class SolidTexture(Feature):
    name = "solid"

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None:
        solid = obj.material.solid
        if solid is None:
            return None
        defines = {"TEXGL_SOLID": "1", f"TEXGL_SOLID_{solid.filter.upper()}": "1"}
        if solid.filter == "supersample":
            defines["TEXGL_SOLID_SAMPLES"] = str(solid.samples)
        return Part(defines=defines, pieces=["solid/solid_albedo.glsl"], hooks=[SOLID_HOOKS],
                    data=SolidDraw(solid, f"objects[{index}].material.solid"))

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        found = set()
        for obj in scene.objects:
            if obj.material.solid is not None:
                found |= {"solid", f"solid:{obj.material.solid.procedure}", f"solid_filter:{obj.material.solid.filter}"}
        return found

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None:
        data = draw.unit(self.name)
        if data is None:
            return
        binder.texture("u_solid_volume", self._volume(frame, data))
        binder.set(**_uniforms(data.solid))

    @staticmethod
    def _volume(frame: Frame, data: SolidDraw) -> moderngl.Texture3D:
        gl, path = frame.gl, data.solid.volume
        if path is None:
            return frame.resources.cached(("solid_volume_none",),
                                          lambda: upload_volume(gl, np.ones((1, 1, 1, 4), np.float32)))
        path = Path(path)
        key = ("solid_volume", str(path), path.stat().st_mtime_ns if path.exists() else 0)
        return frame.resources.cached(key, lambda: upload_volume(gl, _read(path, data.where)))


def _read(path: Path, where: str) -> np.ndarray:
    try:
        return read_volume(path)
    except TexglError as error:
        raise TexglError(error.detail, file=error.file, where=where + ".volume") from None
