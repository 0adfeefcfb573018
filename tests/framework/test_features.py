"""Feature units and passes: a unit contributes to a plan only what it says, the renderer carries out whatever
passes the plan lists, and a unit no object uses leaves the plan and the frame as they were."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from framework.features.base import Feature, Part
from framework.passes import PASSES, register
from framework.features import FEATURES, plan_scene
from framework.plan import PassPlan, make_plan
from framework.scene import load_scene

SCENE = """
size = [16, 16]
[camera]
eye = [0.0, -3.0, 2.0]
[[objects]]
shape = "plane"
material = { shading = "unlit", colour = [0.25, 0.5, 0.75] }
[[objects]]
shape = "cube"
transform = { translate = [0.0, 0.0, 0.5], scale = 0.3 }
material = { shading = "unlit", colour = [1.0, 1.0, 1.0] }
"""


@dataclass(frozen=True)
class Tint:
    gain: float


class TintUnit(Feature):
    """A test unit: halves the albedo of the cube (and only the cube) through the TEXGL_ALBEDO point, and counts
    a pass of its own that runs before the surfaces."""

    name = "tint"

    def draw(self, obj, index, scene, plan):
        if obj.shape != "cube":
            return None
        return Part(defines={"TEXGL_TINT": "1"}, pieces=["tint/tint.glsl"], data=Tint(0.5))

    def passes(self, scene, plan, passes):
        if not any(d.unit("tint") for d in plan.draws):
            return passes
        return [PassPlan("tint_count", self.name), *passes]

    def names(self, scene, plan):
        return {"tint"} if any(d.unit("tint") for d in plan.draws) else set()

    def bind(self, frame, draw, obj, binder):
        binder.set(u_tint=draw.unit("tint").gain)


@pytest.fixture
def tint_unit(monkeypatch, tmp_path):
    import framework.shaders.compose as compose

    unit = TintUnit()
    (tmp_path / "tint").mkdir()
    (tmp_path / "tint" / "tint.glsl").write_text(
        "uniform float u_tint;\n#define TEXGL_ALBEDO(albedo) ((albedo) * u_tint)\n")
    monkeypatch.setattr(compose, "UNIT_PIECES", tmp_path)
    monkeypatch.setitem(PASSES, "tint_count", lambda frame, step: frame.counters.update(tint_passes=1))
    return unit


@pytest.fixture
def with_tint(tint_unit):
    """Every unit and the tint unit, given to the planner and the renderer as any unit list is (nothing patched)."""
    return (*FEATURES, tint_unit)


def test_a_unit_adds_its_piece_define_data_and_pass_only_where_used(write_scene, with_tint):
    plan = make_plan(load_scene(write_scene(SCENE)), with_tint)
    plane, cube = (plan.programs[d.program] for d in plan.draws)
    assert "tint/tint.glsl" in cube.pieces and ("TEXGL_TINT", "1") in cube.defines
    assert "tint/tint.glsl" not in plane.pieces and "TEXGL_TINT" not in dict(plane.defines)
    assert cube.pieces[-1] == "surface_main.glsl" and cube.vertex_pieces[-1] == "surface_vertex.glsl"
    assert [d.unit("tint") for d in plan.draws] == [None, Tint(0.5)]
    assert [p.kind for p in plan.passes] == ["tint_count", "surfaces", "readback"] and "tint" in plan.features


def test_the_renderer_carries_out_the_units_passes_and_bindings(write_scene, with_tint, gl_context):
    from framework.renderer import Renderer

    scene = load_scene(write_scene(SCENE))
    image = Renderer(gl_context, units=with_tint).render(scene)
    assert image.metadata["counters"] == {"tint_passes": 1}
    centre = image.pixels[4, 7, :3]  # the cube, unlit white, tinted by half
    np.testing.assert_allclose(centre, [0.5, 0.5, 0.5], atol=1e-6)
    corner = image.pixels[10, 3, :3]  # the plane, untouched
    np.testing.assert_allclose(corner, [0.25, 0.5, 0.75], atol=1e-6)


def test_a_scene_no_unit_uses_has_only_the_core(write_scene, renderer):
    scene = load_scene(write_scene(SCENE))
    plan = plan_scene(scene)
    assert [p.kind for p in plan.passes] == ["surfaces", "readback"] and plan.units == ()
    assert all(d.units == () for d in plan.draws)
    assert all(p.pieces == ("surface_inputs.glsl", "lighting.glsl", "surface_main.glsl")
               and p.vertex_pieces == ("surface_vertex.glsl",) for p in plan.programs)
    assert all(m.attributes == () for m in plan.meshes)
    assert "counters" not in renderer.render(scene).metadata


def test_a_pass_kind_is_registered_once():
    with pytest.raises(ValueError, match="registered twice"):
        register("surfaces")(lambda frame, step: None)
