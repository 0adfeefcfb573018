"""What a scene pays for its reflections, from the plan and from the resources' counters (never from timings):
nothing without a reflective material; one capture per scene and centre (two mirrors at one centre share it, a
second frame reuses it, another centre makes another); a sphere map only when one is looked up; and the capture
shows the scene without its reflective objects (the slides' "sans l'objet réfléchissant")."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hooks import resolver
from framework.features import plan_scene
from framework.scene import load_scene

pytestmark = pytest.mark.gl

HEAD = """
size = [64, 64]
background = [0.1, 0.1, 0.1]
[camera]
eye = [0.0, -6.0, 0.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]
[[objects]]
shape = "plane"
params = { size = 8.0 }
[objects.transform]
translate = [0.0, 0.0, -1.5]
[objects.material.texture]
procedural = "checker"
params = { size = 32, squares = 4 }
"""


def _object(shape: str, at: tuple, reflection: str | None = None, colour=(1.0, 1.0, 1.0), params="") -> str:
    text = (f'[[objects]]\nshape = "{shape}"\n{params}\n[objects.transform]\ntranslate = {list(at)}\n'
            f'[objects.material]\ncolour = {list(colour)}\n')
    return text + (f"[objects.material.reflection]\n{reflection}\n" if reflection is not None else "")


def _renderer(gl_context):
    from framework.renderer import Renderer

    return Renderer(gl_context, resolver(solution=True))


def _environment_counts(built) -> dict:
    return {k: v for k, v in built.items() if k.startswith("environment")}


def test_no_reflective_material_no_capture(write_scene, gl_context):
    scene = load_scene(write_scene(HEAD + _object("sphere", (0, 0, 0))))
    plan = plan_scene(scene)
    assert [p.kind for p in plan.passes] == ["surfaces", "readback"]
    assert plan.unit("environment") is None and not any("environment" in f for f in plan.features)
    assert not any("TEXGL_ENV" in d for p in plan.programs for d, _ in p.defines)
    assert not any(h.startswith("05_") for p in plan.programs for h in p.hooks)
    renderer = _renderer(gl_context)
    image = renderer.render(scene)
    assert _environment_counts(renderer.resources.built) == {}
    assert "environment_faces" not in image.metadata.get("counters", {})


def test_two_mirrors_at_one_centre_share_one_capture(write_scene, gl_context):
    text = HEAD + _object("sphere", (0, 0, 0), "size = 16") + _object("torus", (0, 0, 0), 'size = 16\nlookup = "cube"',
                                                                        params="params = { major = 1.6, minor = 0.1 }")
    scene = load_scene(write_scene(text))
    plan = plan_scene(scene)
    assert [p.kind for p in plan.passes] == ["environment_capture", "surfaces", "readback"]
    assert len(plan.unit("environment").sources) == 1
    renderer = _renderer(gl_context)
    first = renderer.render(scene)
    assert _environment_counts(renderer.resources.built) == {"environment_capture": 1, "environment_sampler": 1}
    assert first.metadata["counters"]["environment_faces"] == 6
    second = renderer.render(scene)  # the next frame reuses it
    assert renderer.resources.built["environment_capture"] == 1 and "counters" not in second.metadata
    assert np.array_equal(first.pixels, second.pixels)


def test_another_centre_another_capture_and_a_sphere_map_only_when_looked_up(write_scene, gl_context):
    text = (HEAD + _object("sphere", (-1.5, 0, 0), "size = 16")
            + _object("sphere", (1.5, 0, 0), 'size = 16\nlookup = "sphere"'))
    scene = load_scene(write_scene(text))
    plan = plan_scene(scene)
    assert plan.unit("environment").spheres == (False, True)
    renderer = _renderer(gl_context)
    renderer.render(scene)
    counts = _environment_counts(renderer.resources.built)
    assert counts["environment_capture"] == 2 and counts["environment_sphere"] == 1


def _reflection_of_right_half(write_scene, gl_context, red_reflects: bool) -> float:
    """The red in the image's left half: the mirror's reflection (the red ball itself is in the right half)."""
    red = _object("sphere", (1.6, 0, 0), "reflectivity = 0.0\nsize = 16" if red_reflects else None, (1.0, 0.0, 0.0),
                  params="params = { radius = 0.7 }")
    scene = load_scene(write_scene(HEAD + _object("sphere", (-1.0, 0, 0), "size = 32", params="params = { radius = 0.9 }")
                                   + red))
    pixels = _renderer(gl_context).render(scene).pixels
    left = pixels[:, :30]
    return float((left[..., 0] - left[..., 1]).max())


def test_the_capture_leaves_out_every_reflective_object(write_scene, gl_context):
    """A red ball shows in the mirror; the same ball with a (zero) reflectivity of its own is left out of the capture."""
    assert _reflection_of_right_half(write_scene, gl_context, red_reflects=False) > 0.3
    assert _reflection_of_right_half(write_scene, gl_context, red_reflects=True) < 0.05
