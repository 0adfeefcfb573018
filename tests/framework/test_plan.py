"""A scene pays only for the features it uses: asserted from the plan and from `Resources.built`, never timings."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from framework.cli import main
from framework.features import plan_scene
from framework.scene import load_scene
from framework.scene.presets import UNLIT_PLANE

HEAD = """
size = [32, 32]
[camera]
eye = [0.0, -3.0, 2.0]
"""
PLAIN = HEAD + '[[objects]]\nshape = "plane"\n'


def textured(filter: str, count: int = 1, procedural: str = "checker") -> str:
    obj = f"""
[[objects]]
shape = "cube"
[objects.material.texture]
procedural = "{procedural}"
params = {{ size = 64 }}
filter = "{filter}"
"""
    return HEAD + obj * count


def _plan(write_scene, text):
    scene = load_scene(write_scene(text))
    return scene, plan_scene(scene)


@pytest.mark.gl
def test_no_texture_builds_no_texture(write_scene, fresh_renderer):
    scene, plan = _plan(write_scene, PLAIN)
    assert plan.textures == () and "texture" not in plan.features and "mipmaps" not in plan.features
    assert all(d.texture is None for d in plan.draws)
    assert "TEXGL_TEXTURE" not in dict(plan.programs[0].defines)
    fresh_renderer.render(scene, plan)
    built = fresh_renderer.resources.built
    assert built["texture"] == 0 and built["mipmaps"] == 0 and built["sampler"] == 0 and built["pixels"] == 0
    assert built["program"] == 1 and built["mesh"] == 1


@pytest.mark.gl
@pytest.mark.parametrize("filter", ["gl_nearest", "gl_linear"])
def test_no_mip_filter_builds_no_mip_pyramid(filter, write_scene, fresh_renderer):
    scene, plan = _plan(write_scene, textured(filter))
    assert "texture" in plan.features and "mipmaps" not in plan.features
    assert [t.mipmaps for t in plan.textures] == [False]
    fresh_renderer.render(scene, plan)
    built = fresh_renderer.resources.built
    assert built["texture"] == 1 and built["mipmaps"] == 0 and built["program"] == 1


@pytest.mark.gl
@pytest.mark.parametrize("filter", ["gl_trilinear", "gl_anisotropic"])
def test_a_mip_filter_builds_exactly_one_pyramid(filter, write_scene, fresh_renderer):
    scene, plan = _plan(write_scene, textured(filter))
    assert "mipmaps" in plan.features and [t.mipmaps for t in plan.textures] == [True]
    fresh_renderer.render(scene, plan)
    built = fresh_renderer.resources.built
    assert built["texture"] == 1 and built["mipmaps"] == 1 and built["program"] == 1


@pytest.mark.gl
def test_two_objects_sharing_a_texture_build_it_once(write_scene, fresh_renderer):
    scene, plan = _plan(write_scene, textured("gl_trilinear", count=3))
    assert len(plan.draws) == 3 and len(plan.textures) == 1 and len(plan.programs) == 1 and len(plan.meshes) == 1
    assert {d.texture for d in plan.draws} == {0}
    fresh_renderer.render(scene, plan)
    built = fresh_renderer.resources.built
    assert built["pixels"] == 1 and built["texture"] == 1 and built["mipmaps"] == 1
    assert built["program"] == 1 and built["mesh"] == 1


@pytest.mark.gl
def test_different_textures_build_separately(write_scene, fresh_renderer):
    text = textured("gl_linear") + textured("gl_linear", procedural="bricks").replace(HEAD, "")
    scene, plan = _plan(write_scene, text)
    assert len(plan.textures) == 2
    fresh_renderer.render(scene, plan)
    assert fresh_renderer.resources.built["texture"] == 2 and fresh_renderer.resources.built["mipmaps"] == 0


@pytest.mark.gl
def test_a_second_render_builds_nothing_new(write_scene, fresh_renderer):
    scene, plan = _plan(write_scene, textured("gl_trilinear", count=2) + '[[objects]]\nshape = "sphere"\n')
    first = fresh_renderer.render(scene)
    built = dict(fresh_renderer.resources.built)
    assert built["texture"] == 1 and built["program"] == 2 and built["mesh"] == 2
    second = fresh_renderer.render(load_scene(scene.path))  # a fresh load of the same file: same content
    assert dict(fresh_renderer.resources.built) == built
    assert (first.pixels == second.pixels).all()


@pytest.mark.gl
def test_release_keeps_only_the_frameworks_own_programs(gl_context, write_scene):
    """A grader's worker releases what a submission built before the next one; a program of the framework's
    pieces alone (no hook file) is the same for every submission and stays, one with a hook file goes."""
    from framework.hooks import resolver
    from framework.renderer import Renderer

    renderer = Renderer(gl_context, resolver(solution=True))
    framework_only = load_scene(write_scene(textured("gl_linear")))
    hooked = load_scene(Path(__file__).resolve().parents[2] / "scenes/01_mapping/cylinder.toml")
    assert not plan_scene(framework_only).programs[0].hooks and plan_scene(hooked).programs[0].hooks
    for scene in (framework_only, hooked):
        renderer.render(dataclasses.replace(scene, size=(16, 16)))
    assert renderer.resources.built["program"] == 2 and renderer.resources.built["texture"] == 2
    renderer.resources.release()
    for scene in (framework_only, hooked):
        renderer.render(dataclasses.replace(scene, size=(16, 16)))
    assert renderer.resources.built["program"] == 3  # the hooked one again, the framework's kept
    assert renderer.resources.built["texture"] == 4  # data is never kept
    renderer.resources.release()


def test_plan_prints_valid_json(write_scene, capsys):
    path = write_scene(textured("gl_trilinear", count=2))
    assert main(["render", str(path), "--plan"]) == 0
    plan = json.loads(capsys.readouterr().out)
    assert plan["size"] == [32, 32] and [p["kind"] for p in plan["passes"]] == ["surfaces", "readback"]
    assert "mipmaps" in plan["features"] and "texture" in plan["features"]
    assert len(plan["textures"]) == 1 and plan["textures"][0]["mipmaps"] is True and len(plan["draws"]) == 2


def test_plan_of_every_shipped_scene_is_json(capsys):
    for path in sorted((Path(__file__).resolve().parents[2] / "scenes").glob("*.toml")):
        assert main(["render", str(path), "--plan"]) == 0, path
        assert json.loads(capsys.readouterr().out)["draws"], path


@pytest.mark.gl
def test_a_steady_frame_rebuilds_no_geometry_and_rehashes_no_pixels(write_scene, tmp_path, fresh_renderer,
                                                                     monkeypatch):
    import framework.gpu.resources as resources

    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    scene = load_scene(write_scene(textured("gl_trilinear") + '[[objects]]\nshape = "obj"\nfile = "tri.obj"\n'))
    fresh_renderer.render(scene)

    def forbidden(*args, **kwargs):
        raise AssertionError("rebuilt on a steady frame")

    monkeypatch.setattr(resources, "build", forbidden)
    monkeypatch.setattr(resources, "load_obj", forbidden)
    digest = resources._digest

    def text_only(*parts):  # the program's key hashes the composed text; pixels and vertices stay unhashed
        assert all(isinstance(p, str) for p in parts), "pixels or vertices re-hashed on a steady frame"
        return digest(*parts)

    monkeypatch.setattr(resources, "_digest", text_only)
    fresh_renderer.render(scene)


@pytest.mark.gl
def test_array_valued_procedural_parameter_plans_and_renders(write_scene, fresh_renderer):
    text = HEAD + UNLIT_PLANE + """[objects.material.texture]
procedural = "checker"
params = { colour_a = [1.0, 0.0, 0.0], squares = 2 }
"""
    scene, plan = _plan(write_scene, text)
    assert dict(plan.textures[0].params)["colour_a"] == (1.0, 0.0, 0.0)
    pixels = fresh_renderer.render(scene, plan).pixels
    assert np.any(np.all(np.isclose(pixels[..., :3], [1.0, 0.0, 0.0], atol=1e-3), axis=-1))
