"""The student version as handed out: every hook a stub that renders magenta and probes as
"not implemented"; a syntax error in a student's hook file is reported against that file and line."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from solution_probes import ASSIGNMENTS, ROOT, SOLUTIONS, hook_file, run_hook, st_inputs, texel_image

from framework.hooks import resolver
from framework.hookspec import HOOKS
from framework.renderer import Renderer
from framework.scene import load_scene
from framework.shaders.compose import ShaderError

pytestmark = pytest.mark.gl

SCENES = sorted((ROOT / "scenes" / "01_mapping").glob("*.toml")) + sorted((ROOT / "scenes" / "02_reconstruction").glob("*.toml"))
MINE = [n for n, s in HOOKS.items() if s.assignment in ("01_mapping", "02_reconstruction")]
MAGENTA = np.array([1.0, 0.0, 1.0], np.float32)


def _small(scene):
    w, h = scene.size
    return dataclasses.replace(scene, size=(w // 4, h // 4))


@pytest.mark.parametrize("path", SCENES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_stub_render_is_magenta_and_solution_is_not(gl_context, path):
    scene = _small(load_scene(path))
    stub = Renderer(gl_context, resolver()).render(scene).pixels[..., :3]
    solution = Renderer(gl_context, resolver(solution=True)).render(scene).pixels[..., :3]
    background = np.asarray(scene.background, np.float32)[:3]
    is_bg = (stub == background).all(axis=-1)
    is_magenta = (stub == MAGENTA).all(axis=-1)
    plain = np.zeros_like(is_bg)  # objects without a hook (the axes of plane_tiling_negative) are white
    plain |= (stub == 1.0).all(axis=-1)
    assert is_magenta.sum() > 0.1 * is_magenta.size
    assert (is_bg | is_magenta | plain).all(), "a stub pixel is neither background nor exactly magenta"
    assert not (solution == MAGENTA).all(axis=-1).any(), "the solution renders magenta somewhere"


@pytest.mark.parametrize("name", MINE)
def test_stub_probes_report_not_implemented(prober, name):
    n = 64
    args = [np.linspace(-1.0, 1.0, n * 3).reshape(n, 3).astype(np.float32)]
    texture = None
    if name == "tile_index":
        args = [args[0][:, :2], np.ones((n, 2)), np.full((n, 2), 4.0)]
    elif name == "wrap_texel":
        args = [np.arange(2 * n).reshape(n, 2) - n, np.full((n, 2), 5.0), np.zeros(n)]
    elif name.startswith("sample_"):
        args, texture = [st_inputs(4, 4)[:n], np.zeros(n)], texel_image(4, 4)
    stub = run_hook(prober, name, args, base=ASSIGNMENTS, texture=texture)
    assert stub.not_implemented.all() and not stub.implemented
    solved = run_hook(prober, name, args, base=SOLUTIONS, texture=texture)
    assert solved.implemented


@pytest.mark.parametrize("name, needle", [("cylinder_uv", "float r = length(q);"),
                                          ("blend_texels", "vec2 a = u - corner;")])
def test_syntax_error_names_the_hook_file_and_line(prober, gl_context, tmp_path, name, needle):
    hook = "cylinder_uv" if name == "cylinder_uv" else "sample_bilinear"
    source = hook_file(hook)
    lines = source.read_text().splitlines(keepends=True)
    number = next(i for i, line in enumerate(lines, 1) if needle in line)
    lines[number - 1] = lines[number - 1].replace(needle, needle.rstrip(";") + " +;")
    broken = tmp_path / source.name
    broken.write_text("".join(lines))
    args = [np.zeros((4, 3), np.float32)] if hook == "cylinder_uv" else [np.zeros((4, 2)), np.zeros(4)]
    texture = None if hook == "cylinder_uv" else texel_image(2, 2)
    with pytest.raises(ShaderError) as info:
        run_hook(prober, hook, args, file=broken, texture=texture)
    message = str(info.value)
    assert f"{source.name}:{number}:" in message and needle.rstrip(";") + " +;" in message  # quoted
    assert info.value.file == str(broken.resolve()) and info.value.where == f"line {number}"
    # and the same through a render with --hooks DIR
    scene_dir = ROOT / "scenes" / ("01_mapping/cylinder.toml" if hook == "cylinder_uv" else "02_reconstruction/bilinear.toml")
    with pytest.raises(ShaderError) as info:
        Renderer(gl_context, resolver(tmp_path)).render(_small(load_scene(scene_dir)))
    assert f"{source.name}:{number}:" in str(info.value)
