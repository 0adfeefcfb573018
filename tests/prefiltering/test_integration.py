"""The framework side of 03: the plan asks for a pyramid, RIP map or table only when a material's filter needs
one (asserted from the plan and from `built`), the stubs are "not implemented" and render magenta, and the
seam scene shows the seam with automatic derivatives and not with Tarini's."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from framework.hooks import resolver
from framework.hookspec import HOOKS
from framework.features import plan_scene
from framework.renderer import Renderer
from framework.scene import load_scene
from framework.scene.presets import UNLIT_PLANE, full_frame
from framework.textures.procedural import MIP_DEBUG_COLOURS, mip_debug_pyramid

from framework.hooks import ASSIGNMENTS, SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "03_prefiltering"
STUB_DIR = ASSIGNMENTS / "03_prefiltering"

ROOT = SOLUTION_DIR.parent.parent
SCENES = ROOT / "scenes" / "03_prefiltering"

TOP_DOWN = full_frame((64, 64))


def textured(filter_: str, n: int = 1, procedural: str = "checker") -> str:
    obj = UNLIT_PLANE + f"""[objects.material.texture]
procedural = "{procedural}"
params = {{ size = 64 }}
filter = "{filter_}"
"""
    return TOP_DOWN + obj * n


PREFILTERED = ("mip_pyramid", "rip_map", "sat")


@pytest.mark.parametrize("filter_,resource", [("gl_linear", None), ("bilinear", None), ("gl_trilinear", None),
                                              ("mip_nearest", "mip_pyramid"), ("trilinear", "mip_pyramid"),
                                              ("rip", "rip_map"), ("sat", "sat")])
def test_plan_asks_only_for_what_the_filter_needs(write_scene, filter_, resource):
    plan = plan_scene(load_scene(write_scene(textured(filter_))))
    assert [t.prefiltered for t in plan.textures] == [resource]
    assert [f for f in plan.features if f.startswith("prefiltered:")] == ([f"prefiltered:{resource}"] if resource else [])
    if resource:
        assert not plan.textures[0].mipmaps  # GL's own pyramid is not built for a hook filter
        assert "03_prefiltering/prefilter.glsl" in plan.programs[0].hooks


@pytest.mark.gl
@pytest.mark.parametrize("filter_,resource", [("gl_trilinear", None), ("bilinear", None),
                                              ("trilinear", "mip_pyramid"), ("rip", "rip_map"), ("sat", "sat")])
def test_renders_build_only_what_they_use(gl_context, write_scene, filter_, resource):
    r = Renderer(gl_context, resolver(solution=True))
    scene = load_scene(write_scene(textured(filter_, n=2)))  # two objects sharing the texture
    r.render(scene)
    r.render(scene)
    built = {k: r.resources.built[k] for k in PREFILTERED}
    assert built == {k: (1 if k == resource else 0) for k in PREFILTERED}


@pytest.mark.gl
def test_shipped_scenes_without_03_filters_build_no_prefiltered_resource(gl_context):
    r = Renderer(gl_context, resolver(solution=True))
    for path in sorted((ROOT / "scenes").glob("*.toml"))[:4]:
        r.render(dataclasses.replace(load_scene(path), size=(32, 32)))
    assert all(r.resources.built[k] == 0 for k in PREFILTERED)


def test_numpy_stubs_are_not_implemented():
    from framework.hooks import NotImplementedHook, call_python

    img = np.zeros((4, 4, 4), np.float32)
    for name in ("build_mip_pyramid", "build_rip_map", "build_sat"):
        with pytest.raises(NotImplementedHook):
            call_python(STUB_DIR / "prefilter.py", name, img)


@pytest.mark.gl
@pytest.mark.parametrize("name", ["mip_level", "sample_mip_nearest", "sample_trilinear", "sample_rip", "sat_box",
                                  "sample_sat"])
def test_glsl_stubs_are_not_implemented(prober, name):
    args = [np.full((4, 4), 0.25, np.float32)] * 4
    tex = np.full((8, 8, 4), 0.5, np.float32)
    got = prober.run(STUB_DIR / "prefilter.glsl", HOOKS[name].call, args, texture=tex, texture_mipmaps=True)
    assert not got.implemented
    got = prober.run(SOLUTION_DIR / "prefilter.glsl", HOOKS[name].call, args, texture=tex, texture_mipmaps=True)
    assert got.implemented


@pytest.mark.gl
@pytest.mark.parametrize("filter_", ["trilinear", "rip", "sat"])
def test_stub_renders_magenta(gl_context, write_scene, filter_):
    r = Renderer(gl_context, resolver())  # assignments/: the stubs
    image = r.render(load_scene(write_scene(textured(filter_)))).pixels
    np.testing.assert_allclose(image[32, 32, :3], [1, 0, 1])


@pytest.mark.gl
def test_mip_debug_shows_the_level(gl_context, write_scene):
    """mip_debug's pyramid is uploaded as it is: a plane seen 4× minified is level 2's colour, by our trilinear
    and by GL's."""
    assert len(mip_debug_pyramid(64)) == 7
    r = Renderer(gl_context, resolver(solution=True))
    for f in ("trilinear", "gl_trilinear", "mip_nearest"):
        scene = load_scene(write_scene(textured(f, procedural="mip_debug").replace("size = [64, 64]", "size = [16, 16]")))
        px = r.render(scene).pixels[8, 8, :3]
        np.testing.assert_allclose(px, MIP_DEBUG_COLOURS[2], atol=2e-2, err_msg=f)


@pytest.mark.gl
def test_seam_with_automatic_derivatives_and_not_with_tarini(gl_context):
    """seam.toml: the coarse-level pixels (blue > 0: mip_debug levels ≥ 4) in the middle rows, per cylinder."""
    r = Renderer(gl_context, resolver(solution=True))
    scene = load_scene(SCENES / "seam.toml")
    counts = []
    for k in range(2):  # objects[0]: automatic, objects[1]: tarini
        one = dataclasses.replace(scene, objects=(scene.objects[k],))
        one = dataclasses.replace(one, objects=(dataclasses.replace(one.objects[0], transform=dataclasses.replace(
            one.objects[0].transform, translate=(0.0, 0.0, 0.0))),))
        img = r.render(one).pixels
        mid = img[200:330, 180:332]  # the cylinder's front, away from its silhouettes
        counts.append(int((mid[..., 2] > 0.05).sum()))
    auto, tarini = counts
    print(f"seam: {auto} coarse-level pixels with automatic derivatives, {tarini} with Tarini")
    assert tarini == 0, f"{tarini} coarse-level pixels on the front with Tarini's gradients"
    assert auto >= 20, f"only {auto} coarse-level pixels on the seam with automatic derivatives"
