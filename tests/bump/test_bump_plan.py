"""What a bump map and a shadow cost a plan and a frame, from the plan and Resources.built: nothing without them
(no tangent attribute, no bump define, piece, hook or resource, no shadow pass), and with them exactly their own
(the tangents, one height texture, one gradient texture only when `precomputed`, one shadow map pass)."""

from __future__ import annotations

import dataclasses

import pytest

from framework.hooks import resolver
from framework.features import plan_scene
from framework.renderer import Renderer
from framework.scene import load_scene

SCENE = """
size = [32, 32]
[camera]
eye = [0.0, -4.0, 2.0]
[[lights]]
direction = [0.5, 0.5, -1.0]
{shadow}
[[objects]]
shape = "sphere"
params = {{ segments = 16, rings = 8 }}
[objects.material]
colour = [0.8, 0.8, 0.8]
{bump}
[[objects]]
shape = "plane"
params = {{ size = 6.0 }}
"""
BUMP = """[objects.material.bump]
procedural = "bumps"
params = {{ size = 32, count = 4 }}
scale = 0.05
derivatives = "{derivatives}"
displace = {displace}
tessellation = {tessellation}
"""


def scene(write_scene, derivatives=None, displace=False, shadow=False, tessellation=1):
    bump = "" if derivatives is None else BUMP.format(derivatives=derivatives, displace=str(displace).lower(),
                                                       tessellation=tessellation)
    return load_scene(write_scene(SCENE.format(bump=bump, shadow="[lights.shadow]\nsize = 64" if shadow else "")))


def test_no_bump_no_tangents_no_defines(write_scene):
    plan = plan_scene(scene(write_scene))
    assert all(m.attributes == () and m.tessellation == 1 for m in plan.meshes)
    defines = {k for p in plan.programs for k, _ in p.defines}
    assert not any(k.startswith(("TEXGL_BUMP", "TEXGL_TANGENTS", "TEXGL_DISPLACEMENT", "TEXGL_SHADOW")) for k in defines)
    assert not any(piece.startswith(("bump/", "shadow/")) for p in plan.programs for piece in p.pieces + p.vertex_pieces)
    assert not any(h.startswith("04_bump") for p in plan.programs for h in p.hooks)
    assert [s.kind for s in plan.passes] == ["surfaces", "readback"]
    assert plan.textures == () and not {"bump", "shadow"} & set(plan.features)


@pytest.mark.parametrize("derivatives", ["precomputed", "on_the_fly"])
def test_bump_adds_its_own_to_the_bumped_object_only(write_scene, derivatives):
    plan = plan_scene(scene(write_scene, derivatives))
    sphere, floor = plan.draws
    assert plan.meshes[sphere.mesh].attributes == ("tangents",) and plan.meshes[floor.mesh].attributes == ()
    assert ("TEXGL_TANGENTS", "1") in plan.programs[sphere.program].defines
    assert (f"TEXGL_BUMP_{derivatives.upper()}", "1") in plan.programs[sphere.program].defines
    assert plan.programs[floor.program].hooks == () and floor.unit("bump") is None
    assert {"bump", f"bump:{derivatives}"} <= set(plan.features) and "displacement" not in plan.features
    assert len(plan.textures) == 1 and plan.textures[0].filter == "gl_linear"


def test_displacement_tessellates_and_adds_a_vertex_piece(write_scene):
    plan = plan_scene(scene(write_scene, "precomputed", displace=True, tessellation=3))
    sphere = plan.draws[0]
    assert plan.meshes[sphere.mesh].tessellation == 3
    assert plan.programs[sphere.program].vertex_pieces == ("bump/displace_vertex.glsl", "surface_vertex.glsl")
    assert "04_bump/displace.glsl" in plan.programs[sphere.program].hooks and "displacement" in plan.features
    # the displaced mesh's own normal: its neighbours need the normal's derivatives; bump_normal plays no part
    assert plan.meshes[sphere.mesh].attributes == ("normal_derivatives", "tangents")
    assert plan.programs[sphere.program].hooks == ("04_bump/displace.glsl",)
    assert "bump/displaced_normal.glsl" in plan.programs[sphere.program].pieces
    assert "bump/bump_normal.glsl" not in plan.programs[sphere.program].pieces
    assert "bump:precomputed" not in plan.features


def test_shadow_pass_only_when_a_light_asks(write_scene):
    assert "shadow_map" not in [s.kind for s in plan_scene(scene(write_scene, "precomputed")).passes]
    plan = plan_scene(scene(write_scene, shadow=True))
    assert [s.kind for s in plan.passes] == ["shadow_map", "surfaces", "readback"]
    assert all(("TEXGL_SHADOW", "1") in p.defines for p in plan.programs) and "shadow" in plan.features


def test_a_point_light_shadow_is_refused(write_scene):
    from framework.errors import TexglError

    s = scene(write_scene, shadow=True)
    light = dataclasses.replace(s.lights[0], kind="point")
    with pytest.raises(TexglError, match=r"directional light only") as info:
        plan_scene(dataclasses.replace(s, lights=(light,)))
    assert "lights[0].shadow" in str(info.value)


@pytest.mark.gl
def test_resources_built_follow_the_plan(gl_context, write_scene):
    """Counters after one render each, on fresh resources: the gradient texture only for a bump map's `precomputed`
    (once however many frames; a displacement has no use for it), the shadow map only with a shadow, none of them
    without a bump map."""
    built = {}
    for name, kwargs in {"none": {}, "precomputed": {"derivatives": "precomputed"},
                         "on_the_fly": {"derivatives": "on_the_fly"},
                         "displaced": {"derivatives": "precomputed", "displace": True},
                         "shadow": {"shadow": True}}.items():
        r = Renderer(gl_context, resolver(solution=True))
        s = scene(write_scene, **kwargs)
        r.render(s)
        r.render(s)
        built[name] = r.resources.built
    assert built["none"]["height_gradients"] == 0 and built["none"]["texture"] == 0
    assert built["none"]["shadow_map"] == 0
    assert built["precomputed"]["height_gradients"] == 1 and built["precomputed"]["texture"] == 1
    assert built["on_the_fly"]["height_gradients"] == 0 and built["on_the_fly"]["texture"] == 1
    assert built["displaced"]["height_gradients"] == 0 and built["displaced"]["texture"] == 1
    assert built["shadow"]["shadow_map"] == 1 and built["shadow"]["height_gradients"] == 0
