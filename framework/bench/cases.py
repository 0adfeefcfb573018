"""The scenes `texgl bench` measures on (issue 12): the grazing checker plane, the zone plate and a photograph on
the teapot, each as shipped but for its texture's filter, which the bench swaps for each method in turn."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

from framework.scene import load_scene
from framework.scene.schema import Scene

SCENES = Path(__file__).resolve().parents[2] / "scenes"


@dataclass(frozen=True)
class Case:
    name: str
    path: Path


CASES: tuple[Case, ...] = (
    Case("grazing checker plane", SCENES / "03_prefiltering" / "plane_trilinear.toml"),
    Case("zone plate", SCENES / "03_prefiltering" / "zone_plate_trilinear.toml"),
    Case("teapot photograph", SCENES / "teapot.toml"),
)


def with_filter(scene: Scene, filter_: str, size: tuple[int, int]) -> Scene:
    """The scene at `size` with every texture filtered by `filter_` (16× anisotropy where that filter reads it)."""
    objects = []
    for obj in scene.objects:
        tex = obj.material.texture
        if tex is not None:
            tex = dataclasses.replace(tex, filter=filter_, anisotropy=16.0, lod_bias=0.0)
        objects.append(dataclasses.replace(obj, material=dataclasses.replace(obj.material, texture=tex)))
    return dataclasses.replace(scene, objects=tuple(objects), size=size)


def load(case: Case, size: tuple[int, int]) -> Scene:
    return dataclasses.replace(load_scene(case.path), size=size)
