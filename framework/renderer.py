"""Carries out a `RenderPlan`: each of its passes in order (framework/passes/), then the readback's `Image`.

The renderer holds the context and its resources; everything a frame draws comes from the plan and the scene.
"""

from __future__ import annotations

from collections.abc import Sequence

from framework.features import FEATURES, Feature
from framework.gpu.resources import HookResolver, Resources
from framework.image import Image
from framework.passes import PASSES
from framework.passes import core  # noqa: F401  (registers "surfaces" and "readback")
from framework.passes.frame import Frame
from framework.plan import RenderPlan, make_plan
from framework.platforms import Context
from framework.scene.schema import Scene


class Renderer:
    def __init__(self, context: Context, hooks: HookResolver | None = None, python_hooks=None,
                 units: Sequence[Feature] = FEATURES) -> None:
        self.context = context
        self.units = tuple(units)  # the feature units plans are made with (their modules register their passes)
        self.gl = context.gl
        self.resources = Resources(self.gl, hooks, python_hooks)

    def run(self, scene: Scene, plan: RenderPlan | None = None) -> Frame:
        """`plan`'s passes (the scene's own plan if none) carried out on a frame of this renderer's context and
        resources: the frame, with whatever the passes left in its targets."""
        plan = plan or make_plan(scene, self.units)
        frame = Frame(self.gl, self.resources, scene, plan, {u.name: u for u in self.units})
        for step in plan.passes:
            PASSES[step.kind](frame, step)
        return frame

    def render(self, scene: Scene, plan: RenderPlan | None = None) -> Image:
        frame = self.run(scene, plan)
        plan = frame.plan
        image = frame.targets["image"]
        return Image(image.pixels, {"scene": plan.scene, "backend": self.context.backend,
                                    "renderer": self.gl.info["GL_RENDERER"], "features": list(plan.features),
                                    **({"counters": dict(frame.counters)} if frame.counters else {})})
