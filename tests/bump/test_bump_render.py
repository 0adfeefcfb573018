"""Renders with the solution's hooks: the precomputed derivatives (height_gradients) make the same image as the
on-the-fly differences; a bump map changes the shading only, a displacement the silhouette and the cast shadow too;
a stub shows magenta on the bumped object alone."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from framework.hooks import resolver
from framework.renderer import Renderer
from framework.scene import load_scene
from framework.scene.schema import Scene

pytestmark = pytest.mark.gl

ROOT_SCENES = "autograder/assignments/bump/scenes"
SAME_RENDER = 1e-5  # precomputed against on the fly; measured 3.6e-6 (sphere, 128², llvmpipe)


@pytest.fixture(scope="module")
def solution_renderer(gl_context):
    return Renderer(gl_context, resolver(solution=True))


def _with_bump(scene: Scene, index: int, **changes) -> Scene:
    """The scene with object `index`'s bump table changed (None: no bump map)."""
    objects = list(scene.objects)
    obj = objects[index]
    bump = None if changes.get("bump", True) is None else dataclasses.replace(obj.material.bump, **changes)
    objects[index] = dataclasses.replace(obj, material=dataclasses.replace(obj.material, bump=bump))
    return dataclasses.replace(scene, objects=tuple(objects))


def _load(name: str, size=(96, 96)) -> Scene:
    from framework.hooks import ROOT

    return dataclasses.replace(load_scene(ROOT / ROOT_SCENES / f"{name}.toml"), size=size)


@pytest.mark.parametrize("name", ["sphere_precomputed", "plane_on_the_fly"])
def test_precomputed_equals_on_the_fly(solution_renderer, name):
    s = _load(name)
    precomputed = solution_renderer.render(_with_bump(s, 0, derivatives="precomputed")).pixels
    on_the_fly = solution_renderer.render(_with_bump(s, 0, derivatives="on_the_fly")).pixels
    flat = solution_renderer.render(_with_bump(s, 0, bump=None)).pixels
    assert np.abs(precomputed - on_the_fly).max() <= SAME_RENDER
    assert np.abs(precomputed - flat).max() > 0.1, "the bump map changes nothing: the comparison shows nothing"


def _object_mask(pixels: np.ndarray, background) -> np.ndarray:
    return np.any(np.abs(pixels[..., :3] - np.asarray(background, np.float32)) > 1e-6, axis=-1)


def test_silhouettes_and_shadows_change_with_displacement_only(solution_renderer):
    """bump_vs_displacement without its floor (so the background shows the silhouettes) and with it (the floor
    shows the shadows): turning the bump map off changes neither the silhouettes nor the floor's shadows; turning
    the displacement off changes both, on the displaced sphere's side."""
    s = _load("bump_vs_displacement", (160, 96))
    smooth = _with_bump(_with_bump(s, 1, bump=None), 2, bump=None)
    bumped = _with_bump(s, 2, displace=False, tessellation=1)
    displaced = s
    no_floor = lambda scene: dataclasses.replace(scene, objects=scene.objects[1:])  # noqa: E731
    masks = {k: _object_mask(solution_renderer.render(no_floor(v)).pixels, s.background)
             for k, v in {"smooth": smooth, "bumped": bumped, "displaced": displaced}.items()}
    assert np.array_equal(masks["smooth"], masks["bumped"]), "a bump map changed a silhouette"
    changed = masks["bumped"] != masks["displaced"]
    assert changed.sum() > 20, "the displacement left the silhouette as it was"
    half = s.size[0] // 2
    assert not changed[:, :half].any(), "the displacement changed the other sphere's silhouette"
    # the floor: where no sphere covers it in any of the three, its pixels are its shading times the shadow
    covered = masks["smooth"] | masks["bumped"] | masks["displaced"]
    floor = {k: solution_renderer.render(v).pixels[~covered] for k, v in
             {"smooth": smooth, "bumped": bumped, "displaced": displaced}.items()}
    assert np.abs(floor["smooth"] - floor["bumped"]).max() < 1e-6, "a bump map changed a cast shadow"
    assert np.abs(floor["bumped"] - floor["displaced"]).max() > 0.05, "the displacement's shadow did not change"


def test_stubs_render_magenta_on_the_bumped_object_only(gl_context):
    s = _load("bump_vs_displacement", (96, 64))
    pixels = Renderer(gl_context, resolver()).render(s).pixels
    magenta = (pixels[..., 0] == 1) & (pixels[..., 1] == 0) & (pixels[..., 2] == 1)
    floor_only = Renderer(gl_context, resolver()).render(dataclasses.replace(s, objects=s.objects[:1])).pixels
    assert magenta.sum() > 100
    assert not ((floor_only[..., 0] == 1) & (floor_only[..., 1] == 0) & (floor_only[..., 2] == 1)).any()


def test_a_wrong_height_gradients_result_is_one_clear_error(gl_context, tmp_path):
    from framework.errors import TexglError
    from framework.hooks import SOLUTIONS

    for name in ("bump.glsl", "displace.glsl"):
        (tmp_path / name).write_text((SOLUTIONS / "04_bump" / name).read_text())
    (tmp_path / "bump.py").write_text("import numpy as np\n\ndef height_gradients(height, scale, wrap):\n"
                                      "    return np.zeros(height.shape)\n")
    with pytest.raises(TexglError) as info:
        Renderer(gl_context, resolver(tmp_path)).render(_load("sphere_precomputed", (16, 16)))
    text = str(info.value)
    assert "bump.py" in text and "objects[0].material.bump" in text and "(64, 64, 2)" in text
