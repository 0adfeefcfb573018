"""The bump unit (framework/features/bump/): plan side (`draw`, `names`) and render side (`bind`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from framework.camera import model_matrix
from framework.features.base import Feature, Part
from framework.features.bump.gradients import gradient_texture
from framework.plan.types import TexturePlan
from framework.scene.schema import Object, Scene

if TYPE_CHECKING:
    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan

BUMP_HOOKS = "04_bump/bump.glsl"
DISPLACE_HOOKS = "04_bump/displace.glsl"


@dataclass(frozen=True)
class BumpDraw:
    """One bumped draw's plan data: its height texture (an index into RenderPlan.textures) and how it is used."""

    height: int
    derivatives: str  # "precomputed" | "on_the_fly" (unused by a displacement)
    scale: float
    repeat: tuple[float, float]
    displace: bool


def height_plan(obj: Object, index: int) -> TexturePlan:
    """The height image as a texture: GL_LINEAR (what both ways of differentiating assume), the bump's wrap."""
    bump = obj.material.bump
    return TexturePlan(image=str(bump.image) if bump.image else None, procedural=bump.procedural, params=bump.params,
                       where=f"objects[{index}].material.bump", filter="gl_linear", wrap=bump.wrap, mipmaps=False,
                       anisotropy=1.0)


def world_scale(model: np.ndarray) -> float:
    """How much the model matrix scales lengths (exact for a uniform scale: the cube root of |det|): heights are
    in object units, the bump normal is computed in world space."""
    return float(abs(np.linalg.det(model[:3, :3])) ** (1.0 / 3.0))


class BumpMap(Feature):
    name = "bump"

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None:
        bump = obj.material.bump
        if bump is None:
            return None
        data = BumpDraw(height=plan.texture(height_plan(obj, index)), derivatives=bump.derivatives, scale=bump.scale,
                        repeat=bump.repeat, displace=bump.displace)
        if bump.displace:  # the displaced mesh's own normal (displace_vertex.glsl): no bump_normal, no slopes
            return Part(defines={"TEXGL_BUMP": "1", "TEXGL_DISPLACEMENT": "1"}, pieces=["bump/displaced_normal.glsl"],
                        vertex_pieces=["bump/displace_vertex.glsl"], hooks=[DISPLACE_HOOKS],
                        attributes=["tangents", "normal_derivatives"], data=data, tessellation=bump.tessellation)
        defines = {"TEXGL_BUMP": "1", f"TEXGL_BUMP_{bump.derivatives.upper()}": "1"}
        return Part(defines=defines, pieces=["bump/bump_normal.glsl"], hooks=[BUMP_HOOKS], attributes=["tangents"],
                    data=data)

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        found = set()
        for draw in plan.draws:
            data = draw.unit(self.name)
            if data is not None:
                found |= {"bump", "displacement" if data.displace else f"bump:{data.derivatives}"}
        return found

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None:
        data: BumpDraw = draw.unit(self.name)
        tplan = frame.plan.textures[data.height]
        resources = frame.resources
        sampler = resources.sampler(tplan)
        binder.texture("u_height", resources.texture(tplan), sampler)
        binder.set(u_bump_scale=data.scale, u_bump_repeat=data.repeat)
        if data.displace:
            return
        todo = False
        if data.derivatives == "precomputed":
            gradients = gradient_texture(resources, tplan, data.scale)
            binder.texture("u_height_gradients", gradients.texture, sampler)
            todo = gradients.todo
        binder.set(u_bump_todo=int(todo), u_bump_world=world_scale(model_matrix(obj.transform)))
