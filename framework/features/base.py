"""A feature unit: one thing a scene may use (a texture, a bump map, a reflection, antialiasing…), and all it
adds to a frame. The planner asks every unit of `framework.features.FEATURES` in turn; a unit the scene does not
use answers None (or leaves the pass list as it is), so it costs the scene nothing: no define, piece, attribute,
resource or pass.

Plan side (pure, no GL): `draw` (per object), `scene` (per scene, after every draw), `passes`, `names`.
Render side: `bind` (per draw, while a pass draws it).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan, PassPlan
    from framework.scene.schema import Object, Scene


@dataclass
class Part:
    """What one unit adds to one object's draw: the program variant's pieces and defines, the mesh's attributes,
    and the unit's own data for `bind` (hashable: a frozen dataclass, an int…)."""

    defines: dict[str, str] = field(default_factory=dict)
    pieces: list[str] = field(default_factory=list)  # fragment, between lighting.glsl and surface_main.glsl
    vertex_pieces: list[str] = field(default_factory=list)  # before surface_vertex.glsl
    hooks: list[str] = field(default_factory=list)  # "assignment/file", included as "hooks/<file>"
    attributes: list[str] = field(default_factory=list)  # mesh attributes beyond position, normal, uv
    tessellation: int = 1  # the mesh's triangles cut into tessellation² (the finest any unit asks for)
    data: object = None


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
