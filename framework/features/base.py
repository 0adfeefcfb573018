"""A feature unit: one thing a scene may use (a texture, a bump map, a reflection, antialiasing…), and all it
adds to a frame. The planner and the frame are given the units (`framework.features.FEATURES`, passed by the
renderer) and import none of them; the planner asks each in turn, and a unit the scene does not use answers None
(or leaves the pass list as it is), so it costs the scene nothing: no define, piece, attribute, resource or pass.

Plan side (pure, no GL): `draw` (per object), `scene` (per scene, after every draw), `passes`, `names`.
Render side: `bind` (per draw, while a pass draws it).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from framework.plan.types import Part  # noqa: F401  (the units build their Parts from here)

if TYPE_CHECKING:
    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan, PassPlan
    from framework.scene.schema import Object, Scene


class Feature:
    name: str = ""

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None:
        return None

    def scene(self, scene: Scene, plan: PlanBuilder) -> object | None:
        return None

    def passes(self, scene: Scene, plan: PlanBuilder, passes: list[PassPlan]) -> list[PassPlan]:
        return passes

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        return set()

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None:
        return None
