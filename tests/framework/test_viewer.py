"""`texgl view`: the window shows exactly what `texgl render` writes; without a display, a clear error."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

from tests.conftest import ROOT

TEXGL = [sys.executable, "-m", "framework.cli"]


def _pixels(path) -> np.ndarray:
    return oiio.ImageBuf(str(path)).get_pixels(oiio.UINT8)[..., :3].astype(int)


def test_window_shows_the_rendered_image(tmp_path):
    assert shutil.which("xvfb-run"), "xvfb-run is missing: the Debian package xvfb (make setup installs it)"
    scene = ROOT / "scenes" / "sphere.toml"
    shot, render = tmp_path / "window.png", tmp_path / "render.png"
    subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", *TEXGL, "view", str(scene), "--frames", "3",
                    "--screenshot", str(shot)], check=True, cwd=ROOT, timeout=120)
    subprocess.run([*TEXGL, "render", str(scene), "-o", str(render)], check=True, cwd=ROOT, timeout=120)
    assert np.array_equal(_pixels(shot), _pixels(render))


def test_no_display_is_one_clear_line(tmp_path):
    """No DISPLAY, or one that cannot be opened: one line that says what to do (exit 2), no GLFWError first."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    for extra, says in (({}, "there is no display here"), ({"DISPLAY": ":97"}, "cannot open the display")):
        result = subprocess.run([*TEXGL, "view", str(ROOT / "scenes" / "sphere.toml")], cwd=ROOT, env={**env, **extra},
                                capture_output=True, text=True, timeout=60)
        assert result.returncode == 2, result.stderr
        lines = result.stderr.splitlines()
        assert len(lines) == 1 and says in lines[0] and "xvfb-run" in lines[0] and "texgl serve" in lines[0], lines
