"""07_solid's feature unit: solid textures (framework/features/solid/unit.py), its pieces and its volume reader."""

from framework.features.solid.unit import SolidTexture  # noqa: F401
