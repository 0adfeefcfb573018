"""Environments from files: six face images in GL's order and orientation, and an equirectangular image (z up)
resampled into six faces by OpenImageIO, each reflected by a mirror ball seen head-on: the ball's centre reflects
−y, the points 45° to its right, left, top and bottom reflect +x, −x, +z and −z. Bad files: one message, exit 2."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hooks import resolver
from framework.scene import load_scene
from framework.textures.image_file import write_image

pytestmark = pytest.mark.gl

COLOURS = np.array([[1, 0, 0], [0, 1, 1], [0, 1, 0], [1, 0, 1], [0, 0, 1], [1, 1, 0]], np.float32)  # +X … −Z
FACE_KEYS = ("positive_x", "negative_x", "positive_y", "negative_y", "positive_z", "negative_z")
SCENE = """
size = [64, 64]
[camera]
type = "orthographic"
eye = [0.0, -5.0, 0.0]
target = [0.0, 0.0, 0.0]
height = 2.4
[[objects]]
shape = "sphere"
params = {{ segments = 96, rings = 48 }}
[objects.material]
shading = "unlit"
[objects.material.reflection]
{reflection}
"""
# (row, column) of the ball's points whose mirror direction is a face's centre, and that face
POINTS = {(32, 32): 3, (32, 51): 0, (32, 13): 1, (13, 32): 4, (51, 32): 5}


def _render(gl_context, path):
    from framework.renderer import Renderer

    return Renderer(gl_context, resolver(solution=True)).render(load_scene(path)).pixels


def _faces(folder, size: int = 8, sizes=None) -> str:
    lines = ["[objects.material.reflection.faces]"]
    for k, key in enumerate(FACE_KEYS):
        w = (sizes or {}).get(key, size)
        write_image(folder / f"{key}.exr", np.concatenate([np.tile(COLOURS[k], (w, w, 1)), np.ones((w, w, 1))], -1))
        lines.append(f'{key} = "{key}.exr"')
    return "\n".join(lines)


def _equirectangular(path, w: int = 256, h: int = 128) -> None:
    """Each texel coloured by the face its direction lies on: u from +x towards +y, the top row +z."""
    from autograder.assignments.environment.oracle import cube_face_uv

    u, v = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
    phi, theta = 2 * np.pi * u, np.pi * v
    d = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1).reshape(-1, 3)
    face = cube_face_uv(d)[:, 0].astype(int).reshape(h, w)
    write_image(path, np.concatenate([COLOURS[face], np.ones((h, w, 1))], -1))


def _check(pixels: np.ndarray) -> None:
    for (row, col), face in POINTS.items():
        assert np.allclose(pixels[row, col, :3], COLOURS[face], atol=1e-3), (row, col, face, pixels[row, col, :3])


def test_six_face_files_in_gl_order(gl_context, write_scene, tmp_path):
    _check(_render(gl_context, write_scene(SCENE.format(reflection="size = 8\n" + _faces(tmp_path)))))


def test_an_equirectangular_image_z_up(gl_context, write_scene, tmp_path):
    _equirectangular(tmp_path / "sky.exr")
    _check(_render(gl_context, write_scene(SCENE.format(reflection='environment = "sky.exr"\nsize = 16'))))


def _error(cli_in_process, capsys, path, tmp_path) -> str:
    rc = cli_in_process(["render", str(path), "-o", str(tmp_path / "out.png")])
    out, err = capsys.readouterr()
    assert rc == 2 and "Traceback" not in err and err.count("\n") == 1, err
    return err


def test_faces_of_another_size_are_refused(cli_in_process, capsys, write_scene, tmp_path):
    path = write_scene(SCENE.format(reflection=_faces(tmp_path, sizes={"negative_y": 4})))
    err = _error(cli_in_process, capsys, path, tmp_path)
    assert "negative_y.exr" in err and "objects[0].material.reflection.faces.negative_y" in err and "4×4" in err and "8×8" in err


def test_a_missing_face_and_two_sources_are_refused(cli_in_process, capsys, write_scene, tmp_path):
    faces = _faces(tmp_path).replace('negative_z = "negative_z.exr"', "")
    err = _error(cli_in_process, capsys, write_scene(SCENE.format(reflection=faces)), tmp_path)
    assert "objects[0].material.reflection.faces" in err and "missing: negative_z" in err
    both = 'environment = "positive_x.exr"\n' + _faces(tmp_path)
    err = _error(cli_in_process, capsys, write_scene(SCENE.format(reflection=both), "both.toml"), tmp_path)
    assert "objects[0].material.reflection" in err and "at most one of environment" in err
    (tmp_path / "broken.hdr").write_bytes(b"#?RADIANCE\nnot an image")
    err = _error(cli_in_process, capsys, write_scene(SCENE.format(reflection='environment = "broken.hdr"'), "b.toml"),
                 tmp_path)
    assert "broken.hdr" in err and "objects[0].material.reflection.environment" in err
