"""The steps a frame is made of. A plan lists its passes (`PassPlan`, by kind); a runner registered here for each
kind carries one out on the frame (framework/passes/frame.py). The core registers "surfaces" and "readback"
(core.py); a feature unit registers its own runners in its own module (a capture, a shadow map, a resolve…)."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from framework.passes.frame import Frame
    from framework.plan.types import PassPlan

Runner = Callable[["Frame", "PassPlan"], None]
PASSES: dict[str, Runner] = {}


def register(kind: str) -> Callable[[Runner], Runner]:
    def add(runner: Runner) -> Runner:
        if kind in PASSES:
            raise ValueError(f"pass kind {kind!r} registered twice")
        PASSES[kind] = runner
        return runner
    return add
