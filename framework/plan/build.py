"""Scene → `RenderPlan`: every feature unit says what it adds to each draw, to the scene and to the passes.

The planner itself knows only what every frame has: meshes, a shading model, lights, the surfaces pass and the
readback. Everything else comes from the feature units it is given (`framework.features.FEATURES`), in their order;
it imports none of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

from framework.plan.types import (CORE_PASSES, DrawPlan, MeshPlan, Part, PassPlan, ProgramPlan, RenderPlan,
                                  TexturePlan)
from framework.scene.schema import Object, Scene

ATTRIBUTE_DEFINES = {"tangents": "TEXGL_TANGENTS"}  # surface_vertex.glsl reads the attribute under this define


def shared(items: list, item: object) -> int:
    """The index of `item` in `items`, appended if new: equal plan entries share one resource."""
    if item not in items:
        items.append(item)
    return items.index(item)


@dataclass
class PlanBuilder:
    scene: Scene
    meshes: list[MeshPlan] = field(default_factory=list)
    textures: list[TexturePlan] = field(default_factory=list)
    programs: list[ProgramPlan] = field(default_factory=list)
    draws: list[DrawPlan] = field(default_factory=list)

    def texture(self, plan: TexturePlan) -> int:
        return shared(self.textures, plan)


class PlanUnit(Protocol):
    """The plan side of a feature unit (framework/features/base.py), as the planner asks it: the planner is given
    the units (`make_plan(scene, units)`) and imports none of them, so imports run one way."""

    name: str

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None: ...

    def scene(self, scene: Scene, plan: PlanBuilder) -> object | None: ...

    def passes(self, scene: Scene, plan: PlanBuilder, passes: list[PassPlan]) -> list[PassPlan]: ...

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]: ...


def _program(obj: Object, parts: list[Part]) -> ProgramPlan:
    defines = {f"TEXGL_SHADING_{obj.material.shading.upper()}": "1"}
    for part in parts:
        defines.update(part.defines)
        defines.update({ATTRIBUTE_DEFINES[a]: "1" for a in part.attributes if a in ATTRIBUTE_DEFINES})
    pieces = ["surface_inputs.glsl", "lighting.glsl", *(p for part in parts for p in part.pieces), "surface_main.glsl"]
    vertex = [*(p for part in parts for p in part.vertex_pieces), "surface_vertex.glsl"]
    hooks = dict.fromkeys(h for part in parts for h in part.hooks)
    return ProgramPlan(pieces=tuple(dict.fromkeys(pieces)), defines=tuple(sorted(defines.items())),
                       hooks=tuple(hooks), vertex_pieces=tuple(dict.fromkeys(vertex)))


def make_plan(scene: Scene, units: Sequence[PlanUnit]) -> RenderPlan:
    plan = PlanBuilder(scene)
    for i, obj in enumerate(scene.objects):
        parts = {f.name: part for f in units if (part := f.draw(obj, i, scene, plan)) is not None}
        attributes = tuple(sorted({a for part in parts.values() for a in part.attributes}))
        mesh = MeshPlan(shape=obj.shape, params=obj.params, file=str(obj.file) if obj.file else None,
                        attributes=attributes, tessellation=max([1, *(p.tessellation for p in parts.values())]))
        data = tuple((name, part.data) for name, part in parts.items() if part.data is not None)
        plan.draws.append(DrawPlan(object=i, mesh=shared(plan.meshes, mesh),
                                   program=shared(plan.programs, _program(obj, list(parts.values()))), units=data))
    scene_data = tuple((f.name, data) for f in units if (data := f.scene(scene, plan)) is not None)
    passes = list(CORE_PASSES)
    for f in units:
        passes = f.passes(scene, plan, passes)
    names = {f"shading:{o.material.shading}" for o in scene.objects}
    for f in units:
        names |= f.names(scene, plan)
    if any(p.hooks for p in plan.programs):
        names.add("hooks")
    return RenderPlan(
        scene=str(Path(scene.path)), size=scene.size, features=tuple(sorted(names)), meshes=tuple(plan.meshes),
        textures=tuple(plan.textures), programs=tuple(plan.programs), draws=tuple(plan.draws), passes=tuple(passes),
        units=scene_data)
