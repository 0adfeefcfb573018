"""Every feature unit a plan may use, in the order their pieces are composed and their passes inserted.

A new feature is a module (or a folder) here with its unit, its pieces and its pass runners; add it to this list.
"""

from framework.features.base import Feature, Part  # noqa: F401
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
