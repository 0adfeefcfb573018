"""Bad scenes: each gives one TexglError naming the file and the key path; through the CLI, exit code 2 and
one message on stderr with no traceback (`--verbose` adds it)."""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest

from framework.cli import main
from framework.errors import TexglError
from framework.scene import load_scene
from framework.textures import write_image

GOOD = """
size = [64, 64]
[camera]
fov = 40
[[objects]]
shape = "plane"
[objects.material.texture]
procedural = "checker"
"""


def _cli(argv, capsys):
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def _assert_cli_error(capsys, path, *needles, argv=None, run=main):
    rc = run([str(a) for a in (argv or ["render", path, "-o", path.with_suffix(".png")])])
    _, err = capsys.readouterr()
    assert rc == 2, err
    assert "Traceback" not in err
    assert err.startswith("texgl: error: ") and err.count("\n") <= 3, err
    for needle in needles:
        assert needle in err, (needle, err)
    return err


# Errors found while loading: (scene text, what the message must contain).
LOAD_ERRORS = {
    "unknown key": (GOOD.replace("fov = 40", "fvo = 40"), ["camera.fvo", 'did you mean "fov"']),
    "wrong type": (GOOD.replace("fov = 40", 'fov = "wide"'), ["camera.fov", "expected a number", "a string"]),
    "zero size": (GOOD.replace("[64, 64]", "[0, 64]"), ["size", "1 to 8192"]),
    "negative fov": (GOOD.replace("fov = 40", "fov = -30"), ["camera.fov", "between 0 and 180"]),
    "malformed toml": (GOOD.replace("fov = 40", "fov = = 40"), ["not valid TOML"]),
    "unknown shape": (GOOD.replace('"plane"', '"donut"'), ["objects[0].shape", "allowed: plane, cube"]),
    "unknown procedural param": (GOOD.replace('"checker"', '"checker"\nparams = { sqares = 4 }'),
                                 ["objects[0].material.texture.params.sqares", 'did you mean "squares"']),
    "missing texture": (GOOD.replace('procedural = "checker"', 'image = "textures/nope.png"'),
                        ["objects[0].material.texture.image", "not found", "resolved to"]),
    # issue 8 §5: what used to end in a traceback (or a 74.5 GiB allocation) at render time
    "sphere with 2 segments": (GOOD.replace('"plane"', '"sphere"\nparams = { segments = 2 }'),
                               ["objects[0].params.segments", "2: must be from 3 to"]),
    "sphere with 100000 segments": (GOOD.replace('"plane"', '"sphere"\nparams = { segments = 100000 }'),
                                    ["objects[0].params", "3,300,033 vertices", "at most 1,000,000"]),
    "procedural size 20000": (GOOD.replace('"checker"', '"checker"\nparams = { size = 20000 }'),
                              ["objects[0].material.texture.params.size", "must be from 1 to 4096", "256 MiB"]),
    "NaN fov": (GOOD.replace("fov = 40", "fov = nan"), ["camera.fov", "NaN is not allowed"]),
    "infinity in a vector": (GOOD.replace("fov = 40", "eye = [0, -inf, 1]"), ["camera.eye[1]", "infinity is not allowed"]),
    "huge coordinate": (GOOD.replace("fov = 40", "target = [1e30, 0, 0]"), ["camera.target[0]", "1000000"]),
    # checks across the parameters of one shape or procedure, with the builders' defaults filled in
    "torus minor >= major": (GOOD.replace('"plane"', '"torus"\nparams = { minor = 1.5 }'),
                             ["objects[0].params.minor", "must be smaller than major (1.0)"]),
    "uv_grid labels do not fit": (GOOD.replace('"checker"', '"uv_grid"\nparams = { size = 100, cells = 8 }'),
                                  ["texture.params.cells", "too small for labels; use at most 4 cells"]),
    "more squares than pixels": (GOOD.replace('"checker"', '"checker"\nparams = { size = 4 }'),
                                 ["texture.params.squares", "8: must be at most size (4)"]),
    "obj without a file": (GOOD.replace('"plane"', '"obj"'), ["objects[0].file", "missing"]),
    "params of an image texture": (GOOD.replace('procedural = "checker"', 'image = "scene.toml"\nparams = { size = 8 }'),
                                   ["objects[0].material.texture.params", "takes no params"]),
}


@pytest.mark.parametrize("case", LOAD_ERRORS)
def test_load_error(case, write_scene):
    text, needles = LOAD_ERRORS[case]
    path = write_scene(text)
    with pytest.raises(TexglError) as info:
        load_scene(path)
    message = str(info.value)
    assert info.value.file == str(path.resolve())
    for needle in needles:
        assert needle in message, (needle, message)


@pytest.mark.parametrize("case", LOAD_ERRORS)
def test_load_error_through_the_cli(case, write_scene, capsys):
    text, needles = LOAD_ERRORS[case]
    path = write_scene(text)
    _assert_cli_error(capsys, path, str(path.resolve()), *needles)


def _spheres(*segments: int) -> str:
    return "".join(f'[[objects]]\nshape = "sphere"\nparams = {{ segments = {n}, rings = 599 }}\n' for n in segments)


def test_the_vertex_cap_is_for_the_whole_scene_and_counts_a_mesh_once(write_scene):
    """600,000 vertices twice over is too many; the same sphere twice is one mesh, built once."""
    with pytest.raises(TexglError) as info:
        load_scene(write_scene(_spheres(999, 998)))
    assert info.value.where == "objects[1].params"
    assert "599,400 vertices, which brings the scene to 1,199,400; a scene has at most 1,000,000" in str(info.value)
    assert len(load_scene(write_scene(_spheres(999, 999))).objects) == 2


def test_a_scene_file_over_a_mebibyte_is_refused_unread(write_scene):
    with pytest.raises(TexglError, match="larger than 1024 KiB: not a scene file"):
        load_scene(write_scene(GOOD + "#" * (1 << 20)))


def test_missing_texture_names_the_resolved_path(write_scene, tmp_path):
    path = write_scene(GOOD.replace('procedural = "checker"', 'image = "sub/../nope.png"'))
    with pytest.raises(TexglError, match="nope.png") as info:
        load_scene(path)
    assert f"resolved to {(tmp_path / 'nope.png').resolve()}" in str(info.value)


def test_missing_scene_file(tmp_path, capsys):
    _assert_cli_error(capsys, tmp_path / "absent.toml", "scene file not found", str((tmp_path / "absent.toml").resolve()))


@pytest.mark.parametrize("size", ["garbage", "512", "0x512", "512x-1", "99999x99999", ""])
def test_size_garbage(size, write_scene, capsys):
    path = write_scene(GOOD)
    _assert_cli_error(capsys, path, "--size", argv=["render", path, "--size", size, "-o", path.with_suffix(".png")])


@pytest.mark.parametrize("where", ["before", "after"])  # `texgl --verbose render …` and `texgl render … --verbose`
def test_verbose_shows_the_traceback(where, write_scene, capsys):
    path = write_scene(GOOD.replace("fov = 40", "fvo = 40"))
    argv = ["render", str(path), "-o", str(path.with_suffix(".png"))]
    rc = main(["--verbose", *argv] if where == "before" else [*argv, "--verbose"])
    err = capsys.readouterr().err
    assert rc == 2
    assert "Traceback" in err and "camera.fvo" in err
    assert main(argv) == 2 and "Traceback" not in capsys.readouterr().err  # not on without it


# --- errors that surface while rendering (the file is only read then) ------------------------------------

def _truncated_png(path):
    noise = np.random.default_rng(1).random((64, 64, 4), dtype=np.float32)
    write_image(path, noise)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def _text_png(path):
    path.write_text("these are not pixels\n" * 20)


def _huge_png(path):
    write_image(path, np.ones((2, 2, 4), np.float32))
    data = bytearray(path.read_bytes())
    assert data[12:16] == b"IHDR"
    data[16:24] = struct.pack(">II", 100000, 100000)
    data[29:33] = struct.pack(">I", zlib.crc32(bytes(data[12:29])))
    path.write_bytes(bytes(data))


BAD_IMAGES = {"truncated": (_truncated_png, "cannot read"), "not an image": (_text_png, "cannot read as an image"),
              "100000x100000": (_huge_png, "")}


@pytest.mark.gl
@pytest.mark.parametrize("case", BAD_IMAGES)
def test_bad_image_surfaces_at_render_time_with_the_key_path(case, write_scene, tmp_path, renderer,
                                                             cli_in_process, capsys):
    make, needle = BAD_IMAGES[case]
    make(tmp_path / "bad.png")
    path = write_scene(GOOD.replace('procedural = "checker"', 'image = "bad.png"'))
    scene = load_scene(path)  # the file exists: loading is fine
    with pytest.raises(TexglError) as info:
        renderer.render(scene)
    message = str(info.value)
    assert "objects[0].material.texture" in message and str((tmp_path / "bad.png").resolve()) in message
    assert needle in message
    if case == "100000x100000":
        assert "100000" in message or "cannot read as an image" in message
    _assert_cli_error(capsys, path, "objects[0].material.texture", "bad.png", needle, run=cli_in_process)


OBJ_OUT_OF_RANGE = """\
# three corners, one face pointing past them
v 0 0 0
v 1 0 0
v 0 1 0
f 1 2 3
f 1 2 7
"""


@pytest.mark.gl
def test_obj_with_out_of_range_indices(write_scene, tmp_path, renderer, cli_in_process, capsys):
    obj = tmp_path / "broken.obj"
    obj.write_text(OBJ_OUT_OF_RANGE)
    path = write_scene('[[objects]]\nshape = "obj"\nfile = "broken.obj"\n')
    with pytest.raises(TexglError) as info:
        renderer.render(load_scene(path))
    assert info.value.file == str(obj.resolve()) or info.value.file == str(obj)
    assert "line 6" in str(info.value) and "out of range" in str(info.value)
    _assert_cli_error(capsys, path, "broken.obj", "line 6", "out of range", run=cli_in_process)


def test_a_numpy_hook_that_raises_names_its_own_file_and_line(tmp_path, cli_in_process, capsys):
    """A student's bug in a numpy hook is bad input: exit 2, their file and line, their frames only."""
    from tests.conftest import ROOT

    hooks = tmp_path / "hooks"
    hooks.mkdir()
    (hooks / "prefilter.py").write_text("def build_mip_pyramid(image):\n    return [image][5]\n")
    (hooks / "prefilter.glsl").write_text((ROOT / "assignments" / "03_prefiltering" / "prefilter.glsl").read_text())
    scene = ROOT / "scenes" / "03_prefiltering" / "plane_trilinear.toml"
    code = cli_in_process(["render", str(scene), "--hooks", str(hooks), "--size", "32x32", "-o", str(tmp_path / "x.png")])
    err = capsys.readouterr().err
    assert code == 2
    assert f"{hooks / 'prefilter.py'}: line 2: build_mip_pyramid() raised IndexError" in err
    assert "return [image][5]" in err and "Traceback" not in err and "framework/" not in err
