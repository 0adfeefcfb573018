"""06_antialiasing's unit: supersampling (regular, jittered, random, adaptive) resolved by the student's filter,
and GL's MSAA as the peer. A scene with an `[antialiasing]` table has its "surfaces" pass replaced by the
accumulation passes (one sub-pixel offset of the projection each, into the sample store) and a resolve; a scene
without one is planned and rendered exactly as before (this unit adds nothing to it)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from framework.features.antialiasing import passes as _passes  # noqa: F401  (registers the runners)
from framework.features.base import Feature
from framework.plan.types import PassPlan

if TYPE_CHECKING:
    from framework.plan.build import PlanBuilder
    from framework.scene.schema import Scene

@dataclass(frozen=True)
class AntialiasingPlan:
    pattern: str
    samples: int
    filter: str
    radius: float
    threshold: float
    levels: tuple[int, int]
    seed: int
    tile: int = 1
    spread: int = 0
    recheck: bool = True


class Antialiasing(Feature):
    name = "antialiasing"

    def scene(self, scene: Scene, plan: PlanBuilder) -> AntialiasingPlan | None:
        aa = scene.antialiasing
        if aa is None:
            return None
        return AntialiasingPlan(aa.pattern, aa.samples, aa.filter, aa.radius, aa.threshold, tuple(aa.levels),
                                aa.seed, aa.tile, aa.spread, aa.recheck)

    def passes(self, scene: Scene, plan: PlanBuilder, passes: list[PassPlan]) -> list[PassPlan]:
        aa = scene.antialiasing
        if aa is None:
            return passes
        if aa.pattern == "msaa":
            steps = [PassPlan("aa_msaa", self.name, (("samples", aa.samples),))]
        else:
            first = "aa_adaptive" if aa.pattern == "adaptive" else "aa_accumulate"
            steps = [PassPlan(first, self.name), PassPlan("aa_resolve", self.name)]
        out: list[PassPlan] = []
        for p in passes:
            out.extend(steps if p.kind == "surfaces" else [p])
        return out

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        aa = scene.antialiasing
        if aa is None:
            return set()
        found = {"antialiasing", f"antialiasing:{aa.pattern}"}
        if aa.pattern != "msaa":
            found |= {f"aa_filter:{aa.filter}", "hooks"}
        return found
