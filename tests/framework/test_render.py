"""What a render's pixels must be: background, constant colour, texture orientation, Lambert's cos θ, sRGB
output, --size, and shader errors reported against the piece's own file and line."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import OpenImageIO as oiio
import pytest

from framework.gpu.resources import compile_program
from framework.scene import load_scene
from framework.errors import TexglError
from framework.hooks import resolver
from framework.renderer import Renderer
from framework.scene.presets import UNLIT_PLANE, full_frame
from framework.shaders.compose import ShaderError, compose
from framework.textures import generate, read_image

pytestmark = pytest.mark.gl

def top_down(w: int, h: int) -> str:
    """The full-frame orthographic camera (presets.FULL_FRAME_CAMERA: pixel (i, j) of an N × N image sees
    u = (i + 0.5) / N, v = 1 − (j + 0.5) / N on the default plane) over a w × h image."""
    return full_frame((w, h), background=(0.1, 0.2, 0.3))


def plane(material: str, w: int = 64, h: int = 64, lights: str = "") -> str:
    return top_down(w, h) + lights + '\n[[objects]]\nshape = "plane"\n[objects.material]\n' + material


def test_background_where_nothing_is_drawn(write_scene, renderer, tmp_path):
    scene = load_scene(write_scene(top_down(40, 30)))
    image = renderer.render(scene)
    assert image.size == (40, 30)
    expected = np.array([0.1, 0.2, 0.3, 1.0], np.float32)
    assert (image.pixels == expected).all()
    image.save(tmp_path / "bg.exr")  # linear float: exactly the scene's value
    assert (read_image(tmp_path / "bg.exr") == expected).all()


def test_unlit_constant_colour_is_exact(write_scene, renderer):
    scene = load_scene(write_scene(plane('shading = "unlit"\ncolour = [0.25, 0.5, 0.75]\n')))
    pixels = renderer.render(scene).pixels
    assert (pixels == np.array([0.25, 0.5, 0.75, 1.0], np.float32)).all()  # the plane fills the frame


def test_the_background_shows_around_a_smaller_object(write_scene, renderer):
    text = plane('shading = "unlit"\ncolour = [1.0, 1.0, 1.0]\n').replace(
        '[[objects]]\nshape = "plane"\n', '[[objects]]\nshape = "plane"\n[objects.transform]\nscale = 0.5\n')
    pixels = renderer.render(load_scene(write_scene(text))).pixels
    assert (pixels[32, 32, :3] == 1).all() and (pixels[0, 0, :3] == np.float32([0.1, 0.2, 0.3])).all()
    assert (pixels[16:48, 16:48, :3] == 1).all() and (pixels[:15, :, :3] != 1).all()


def test_textured_orthographic_plane_reproduces_the_texture(write_scene, renderer):
    material = 'shading = "unlit"\n[objects.material.texture]\nprocedural = "uv_grid"\n' \
               'params = { size = 256, cells = 8 }\nfilter = "gl_nearest"\n'
    pixels = renderer.render(load_scene(write_scene(plane(material, 256, 256)))).pixels
    texture = generate("uv_grid", size=256, cells=8)
    # One pixel per texel, sampled at texel centres: the render is the texture, the right way up.
    assert np.array_equal(pixels, texture)
    # Cell A0 (the darkest row, first column) is at the bottom-left of the output image.
    cell = 32
    corners = {"bottom-left": pixels[-cell:, :cell], "top-left": pixels[:cell, :cell],
               "bottom-right": pixels[-cell:, -cell:]}
    lum = {k: float(np.median(v[..., :3].mean(axis=2))) for k, v in corners.items()}
    assert lum["bottom-left"] < lum["top-left"]  # row 0 is darkest, row 7 brightest
    a0 = texture[-cell + 4, 4]  # inside A0, away from its edge lines
    assert np.array_equal(pixels[-cell + 4, 4], a0) and not np.array_equal(pixels[4, 4], a0)


def _lit_plane(write_scene, renderer, degrees: float) -> float:
    t = math.radians(degrees)
    light = f'[[lights]]\ntype = "directional"\ndirection = [{math.sin(t)!r}, 0.0, {-math.cos(t)!r}]\nintensity = 1.0\n'
    scene = load_scene(write_scene(plane('shading = "lambert"\nambient = 0.0\n', 16, 16, light)))
    pixels = renderer.render(scene).pixels
    assert np.ptp(pixels[..., :3]) < 1e-6  # a directional light on a flat plane: uniform
    return float(pixels[8, 8, 0])


def test_lambert_follows_cos_theta(write_scene, renderer):
    head_on = _lit_plane(write_scene, renderer, 0.0)
    assert head_on == pytest.approx(1.0, abs=1e-6)
    assert _lit_plane(write_scene, renderer, 60.0) / head_on == pytest.approx(0.5, abs=1e-3)
    assert _lit_plane(write_scene, renderer, 45.0) / head_on == pytest.approx(math.sqrt(0.5), abs=1e-3)
    assert _lit_plane(write_scene, renderer, 100.0) == 0.0  # behind the surface: no light, no ambient


def test_png_output_is_srgb_encoded(write_scene, renderer, tmp_path):
    scene = load_scene(write_scene(plane('shading = "unlit"\ncolour = [0.21404, 0.21404, 0.21404]\n', 8, 8)))
    renderer.render(scene).save(tmp_path / "grey.png")
    inp = oiio.ImageInput.open(str(tmp_path / "grey.png"))
    raw = inp.read_image(0, 0, 0, 4, oiio.UINT8)
    inp.close()
    assert abs(int(raw[4, 4, 0]) - 128) <= 1 and raw[4, 4, 3] == 255


def test_size_override(write_scene, tmp_path, cli_in_process, capsys):
    path = write_scene(plane('shading = "unlit"\n'))
    assert cli_in_process(["render", str(path), "--size", "48x20", "-o", str(tmp_path / "small.exr")]) == 0
    assert "48×20" in capsys.readouterr().out
    assert read_image(tmp_path / "small.exr").shape == (20, 48, 4)


def test_size_override_in_the_api(write_scene, renderer):
    scene = dataclasses.replace(load_scene(write_scene(plane('shading = "unlit"\n'))), size=(33, 17))
    assert renderer.render(scene).pixels.shape == (17, 33, 4)


# --- shader errors point at the piece's own file and line --------------------------------------------------

TOP = """\
// a fragment shader made of two hook pieces, the framework's support piece included
#include "hook_support.glsl"
out vec4 colour;
void main() {{ colour = vec4({value}); }}
"""
BROKEN = """\
// a piece with a syntax error on line 3
float helper() {{ return 1.0; }}
{line3}
"""


def _compile(gl_context, tmp_path, value: str, line3: str):
    (tmp_path / "top.glsl").write_text(TOP.format(value=value))
    (tmp_path / "broken.glsl").write_text(BROKEN.format(line3=line3))
    search = {"top.glsl": tmp_path / "top.glsl", "broken.glsl": tmp_path / "broken.glsl"}
    fragment = compose(["surface_inputs.glsl", "broken.glsl", "top.glsl"], search=search)
    vertex = compose(["surface_vertex.glsl"])
    return compile_program(gl_context.gl, vertex, fragment)


def test_shader_syntax_error_names_the_piece_and_line(gl_context, tmp_path):
    with pytest.raises(ShaderError) as info:
        _compile(gl_context, tmp_path, "1.0", "vec3 oops = vec3(1.0) + ;")
    assert info.value.file == str((tmp_path / "broken.glsl").resolve()) and info.value.where == "line 3"
    message = str(info.value)
    assert "broken.glsl:3:" in message and "vec3 oops" in message  # the line is quoted


def test_shader_error_after_an_include_keeps_the_including_files_lines(gl_context, tmp_path):
    with pytest.raises(ShaderError) as info:
        _compile(gl_context, tmp_path, "undeclared_name", "// nothing wrong here")
    assert info.value.file == str((tmp_path / "top.glsl").resolve()) and info.value.where == "line 4"
    assert "undeclared_name" in str(info.value)


def test_the_same_pieces_without_errors_compile(gl_context, tmp_path):
    assert _compile(gl_context, tmp_path, "helper()", "// fine") is not None


@pytest.mark.parametrize("filter", ["gl_trilinear", "trilinear"])
def test_lod_bias_shifts_the_chosen_level(filter, write_scene, renderer):
    """On the mip_debug texture (a colour per level), a bias of +1 shows the colour one level coarser."""
    from framework.textures.procedural import MIP_DEBUG_COLOURS

    def centre(bias: float) -> np.ndarray:
        text = full_frame((64, 64)) + UNLIT_PLANE + f"""
[objects.material.texture]
procedural = "mip_debug"
params = {{ size = 256 }}
filter = "{filter}"
lod_bias = {bias}
"""
        scene = load_scene(write_scene(text))
        r = renderer if filter.startswith("gl_") else Renderer(renderer.context, resolver(solution=True))
        return r.render(scene).pixels[32, 32, :3]

    # 256 texels over 64 pixels: ρ = 4, λ = 2; with bias 1, λ = 3
    np.testing.assert_allclose(centre(0.0), MIP_DEBUG_COLOURS[2], atol=2e-2)
    np.testing.assert_allclose(centre(1.0), MIP_DEBUG_COLOURS[3], atol=2e-2)


def test_lod_bias_on_a_filter_without_levels_is_an_error(write_scene):
    text = full_frame((8, 8)) + UNLIT_PLANE + '[objects.material.texture]\nprocedural = "checker"\nfilter = "gl_linear"\nlod_bias = 1\n'
    with pytest.raises(TexglError, match=r'objects\[0\]\.material\.texture\.lod_bias.*gl_trilinear'):
        load_scene(write_scene(text))


def test_a_hook_rewritten_within_one_clock_tick_is_used(tmp_path, write_scene, gl_context):
    """The grader's worker rewrites hook files faster than modification times tick: versions go by content."""
    import os

    hooks = tmp_path / "hooks"
    hooks.mkdir()
    hook = hooks / "mapping.glsl"
    text = full_frame((8, 8)) + UNLIT_PLANE + """
[objects.material.texture]
procedural = "checker"
params = { size = 64, squares = 2 }
mapping = "planar"
filter = "gl_nearest"
"""
    scene = load_scene(write_scene(text))
    r = Renderer(gl_context, resolver(hooks))
    hook.write_text("vec2 planar_uv(vec3 p) { return vec2(0.10, 0.10); }\n")
    stamp = hook.stat()
    first = r.render(scene).pixels[4, 4].copy()
    hook.write_text("vec2 planar_uv(vec3 p) { return vec2(0.60, 0.10); }\n")  # same size
    os.utime(hook, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))  # and the same modification time
    second = r.render(scene).pixels[4, 4]
    assert not np.array_equal(first, second)
