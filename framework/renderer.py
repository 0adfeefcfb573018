"""Carries out a `RenderPlan`: each of its passes in order (framework/passes/), then the readback's `Image`.

The renderer holds the context and its resources; everything a frame draws comes from the plan and the scene.
"""

from __future__ import annotations

from framework.gpu.resources import HookResolver, Resources
from framework.image import Image
from framework.passes import PASSES
from framework.passes import core  # noqa: F401  (registers "surfaces" and "readback")
from framework.passes.frame import Frame
from framework.plan import RenderPlan, make_plan
from framework.platforms import Context
from framework.scene.schema import Scene


class Renderer:
    def __init__(self, context: Context, hooks: HookResolver | None = None, python_hooks=None) -> None:
        self.context = context
        self.gl = context.gl
        self.resources = Resources(self.gl, hooks, python_hooks)

    def render(self, scene: Scene, plan: RenderPlan | None = None) -> Image:
        plan = plan or make_plan(scene)
        frame = Frame(self.gl, self.resources, scene, plan)
        for step in plan.passes:
            PASSES[step.kind](frame, step)
        image = frame.targets["image"]
        return Image(image.pixels, {"scene": plan.scene, "backend": self.context.backend,
                                    "renderer": self.gl.info["GL_RENDERER"], "features": list(plan.features),
                                    **({"counters": dict(frame.counters)} if frame.counters else {})})
