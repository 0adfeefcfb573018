"""The shadow unit: plan side (`draw`, `passes`, `names`), render side (`bind`); the pass runner is passes.py."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from framework.camera import gl_bytes
from framework.errors import TexglError
from framework.features.base import Feature, Part
from framework.features.shadow import passes
from framework.plan.types import PassPlan
from framework.scene.schema import Object, Scene

if TYPE_CHECKING:
    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan


@dataclass(frozen=True)
class ShadowDraw:
    light: int  # the scene's light whose shadow map this draw reads


def shadowed_light(scene: Scene) -> int | None:
    """The first light with a shadow table (one shadow map per frame), or None; a point light's is refused."""
    for i, light in enumerate(scene.lights):
        if light.shadow is not None:
            if light.kind != "directional":
                raise TexglError("a shadow map is made for a directional light only; this light is a point light",
                                 file=scene.path, where=f"lights[{i}].shadow")
            return i
    return None


class ShadowMap(Feature):
    name = "shadow"

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None:
        light = shadowed_light(scene)
        if light is None:
            return None
        return Part(defines={"TEXGL_SHADOW": "1"}, pieces=["shadow/shadow_lookup.glsl"], data=ShadowDraw(light))

    def passes(self, scene: Scene, plan: PlanBuilder, steps: list[PassPlan]) -> list[PassPlan]:
        light = shadowed_light(scene)
        if light is None or not plan.draws:
            return steps
        at = next(i for i, s in enumerate(steps) if s.kind == "surfaces")
        return [*steps[:at], PassPlan(passes.KIND, self.name, (("light", light),)), *steps[at:]]

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        return {"shadow"} if shadowed_light(scene) is not None and plan.draws else set()

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None:
        made = frame.targets.get(passes.TARGET)
        if made is None:  # the shadow pass itself is drawing: nothing to read yet
            binder.set(u_shadow_ready=0)
            return
        binder.texture("u_shadow_map", made.texture, passes.sampler(frame.resources))
        binder.set(u_shadow_ready=1, u_shadow_light=made.light, u_shadow_matrix=gl_bytes(made.view_proj),
                   u_shadow_bias=made.bias, u_shadow_offset=made.offset)
