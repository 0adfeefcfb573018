"""The same scene gives bit-identical pixels: twice in one process, in two processes, and through EGL and
OSMesa (both Mesa llvmpipe here). OSMesa missing is a failure, not a skip: the project installs libosmesa6."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from framework.scene import load_scene
from framework.textures import read_image

pytestmark = pytest.mark.gl

ROOT = Path(__file__).resolve().parents[2]
# Texture, mip pyramid, lighting with specular, perspective: most of the pipeline.
SCENE = ROOT / "scenes" / "torus.toml"
SIZE = "96x96"


def _texgl(*args: str, backend: str | None = None) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "TEXGL_BACKEND"}
    argv = [sys.executable, "-m", "framework.cli"] + (["--backend", backend] if backend else []) + list(args)
    return subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    """EXR renders of SCENE from separate processes: egl twice, osmesa once; and each backend's renderer."""
    out = tmp_path_factory.mktemp("determinism")
    images, renderers = {}, {}
    for name, backend in [("egl-1", "egl"), ("egl-2", "egl"), ("osmesa", "osmesa")]:
        path = out / f"{name}.exr"
        done = _texgl("render", str(SCENE), "--size", SIZE, "-o", str(path), backend=backend)
        assert done.returncode == 0, f"texgl --backend {backend} render failed:\n{done.stderr}"
        images[name] = read_image(path)
    for backend in ("egl", "osmesa"):
        done = _texgl("info", "--json", backend=backend)
        assert done.returncode == 0, done.stderr
        renderers[backend] = json.loads(done.stdout)["renderer"]
    return images, renderers


def test_two_renders_in_one_process_are_identical(renderer):
    scene = dataclasses.replace(load_scene(SCENE), size=(96, 96))
    first, second = renderer.render(scene), renderer.render(scene)
    assert first.pixels.tobytes() == second.pixels.tobytes()


def test_two_processes_are_identical(renders):
    images, _ = renders
    assert images["egl-1"].shape == (96, 96, 4)
    assert np.array_equal(images["egl-1"], images["egl-2"])


def test_egl_and_osmesa_are_identical(renders):
    images, renderers = renders
    if renderers["egl"] != renderers["osmesa"]:  # EGL on a GPU driver: a different rasteriser entirely
        assert np.abs(images["egl-1"] - images["osmesa"]).mean() < 0.01, renderers
        return
    assert np.array_equal(images["egl-1"], images["osmesa"]), renderers


def test_in_process_render_matches_the_command(renders, renderer):
    images, _ = renders
    scene = dataclasses.replace(load_scene(SCENE), size=(96, 96))
    if renderer.context.backend == "egl":
        assert np.array_equal(renderer.render(scene).pixels, images["egl-1"])
