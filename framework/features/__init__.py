"""Every feature unit a plan may use, in the order their pieces are composed and their passes inserted.

A new feature is a module (or a folder) here with its unit, its pieces and its pass runners; add it to this list.
The list lives here, where neither the planner nor the passes look: the renderer gives it to them (`Renderer(...,
units=FEATURES)`, `make_plan(scene, FEATURES)`), so imports run one way: scene → plan → resources → passes → image.
"""

from __future__ import annotations

from framework.features.base import Feature, Part  # noqa: F401
from framework.plan import RenderPlan, make_plan
from framework.scene.schema import Scene
from framework.features.bump import BumpMap
from framework.features.environment import Environment
from framework.features.shadow import ShadowMap
from framework.features.solid import SolidTexture
from framework.features.texture import SurfaceTexture
from framework.features.antialiasing import Antialiasing

FEATURES: tuple[Feature, ...] = (
    SurfaceTexture(),
    BumpMap(),
    ShadowMap(),
    SolidTexture(),
    Environment(),
    Antialiasing(),  # 06_antialiasing
)


def plan_scene(scene: Scene) -> RenderPlan:
    """The scene's plan with every unit above: what the renderer makes when it is given no plan."""
    return make_plan(scene, FEATURES)
