"""05_environment's unit: a reflective material (`[objects.material.reflection]`) reflects an environment, captured
from the scene around the object's centre (six cube faces, the scene drawn without its reflective objects) or read
from files, looked up through the student's hooks as a cube map or a sphere map (derived from the cube).

A scene without a reflective material gets nothing from this unit: no define, piece, hook, pass or resource.
The capture pass ("environment_capture", capture.py) runs before the surfaces and builds each of the plan's
environments once per content (Resources.cached: one "environment_capture" for two mirrors at one centre).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from framework.features.base import Feature, Part
from framework.features.environment import capture  # registers the "environment_capture" pass
from framework.features.environment.plan import (CAPTURE, EnvironmentPlan, ReflectionDraw, environment_plan,
                                                 reflection_draw)
from framework.plan.types import PassPlan

if TYPE_CHECKING:
    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan
    from framework.scene.schema import Object, Scene

ENVIRONMENT_HOOKS = "05_environment/environment.glsl"


def _reflective(plan: PlanBuilder) -> list[ReflectionDraw]:
    return [d.unit("environment") for d in plan.draws if d.unit("environment") is not None]


class Environment(Feature):
    name = "environment"

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None:
        data = reflection_draw(obj, index)
        if data is None:
            return None
        defines = {}
        if data.lookup == "sphere":
            defines["TEXGL_ENV_SPHERE"] = "1"
        if data.fresnel:
            defines["TEXGL_ENV_FRESNEL"] = "1"
        return Part(defines=defines, pieces=["environment/reflection.glsl"], hooks=[ENVIRONMENT_HOOKS], data=data)

    def scene(self, scene: Scene, plan: PlanBuilder) -> EnvironmentPlan | None:
        return environment_plan(_reflective(plan))

    def passes(self, scene: Scene, plan: PlanBuilder, passes: list[PassPlan]) -> list[PassPlan]:
        if not _reflective(plan):
            return passes
        return [PassPlan(CAPTURE, self.name), *passes]  # before every pass that draws the surfaces

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        draws = _reflective(plan)
        if not draws:
            return set()
        found = {"environment", *(f"environment:{d.source.kind}" for d in draws),
                 *(f"environment:{d.lookup}" for d in draws)}
        return found | ({"environment:fresnel"} if any(d.fresnel for d in draws) else set())

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None:
        data: ReflectionDraw = draw.unit(self.name)
        made = frame.targets[CAPTURE][data.source]
        texture = made.sphere if data.lookup == "sphere" else made.strip
        binder.texture("u_environment", texture, capture.sampler(frame))
        binder.set(u_reflectivity=data.reflectivity, u_env_view=capture.view_rotation_bytes(frame.scene.camera))
