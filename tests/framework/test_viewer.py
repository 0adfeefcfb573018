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


def test_compare_keys_show_the_difference_flip_to_the_reference_and_zoom(tmp_path):
    """`texgl view NAME` under Xvfb, keys pressed by --keys, S saving what the window shows: 3 the grader's
    difference ×16 (as render --compare's third panel), space from the render to the reference, + + zoom ×4 about
    the window's centre (the cursor is outside it), texel for square."""
    from autograder.side_by_side import GAP, LABEL_HEIGHT
    from framework.look import srgb8, target

    reference = srgb8(target("sphere").reference).astype(int)
    h, w = reference.shape[:2]
    compared = tmp_path / "compare.png"
    subprocess.run([*TEXGL, "render", "sphere", "--compare", "-o", str(compared)], check=True, cwd=ROOT, timeout=120,
                   capture_output=True)
    difference = _pixels(compared)[LABEL_HEIGHT:, 2 * (w + GAP):]  # render --compare's third panel
    assert difference.max() > 200  # the stubs' magenta differs
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", *TEXGL, "view", "sphere", "--frames", "1",
                           "--keys", "3s1 s++s"], cwd=tmp_path, env=env, timeout=120, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    shots = [_pixels(tmp_path / "out" / f"sphere-view-{n}.png") for n in (1, 2, 3)]
    assert np.array_equal(shots[0], difference)
    assert np.abs(shots[1] - reference).max() <= 1
    centre = reference[h * 3 // 8:h * 5 // 8, w * 3 // 8:w * 5 // 8].repeat(4, axis=0).repeat(4, axis=1)
    assert np.abs(shots[2] - centre).max() <= 1 and len(np.unique(centre.reshape(-1, 3), axis=0)) > 50


def test_view_state_keys_zoom_and_readout():
    from framework.look import readout
    from framework.viewer import ViewState, image_point, pressed

    size = (128, 64)
    state = pressed(ViewState(), "3", (0, 0), size, has_reference=True)
    assert state.mode == "difference"
    assert pressed(state, " ", (0, 0), size, True).mode == "render"
    assert pressed(ViewState(), " ", (0, 0), size, True).mode == "reference"
    assert pressed(ViewState(), "2", (0, 0), size, has_reference=False).mode == "render"  # nothing to show
    zoomed = pressed(ViewState(), "+", (100, 10), size, True)
    assert zoomed.zoom == 2 and image_point(zoomed, (100, 10)) == (100, 10)  # the point under the cursor stays
    deeper = pressed(zoomed, "+", (100, 10), size, True)
    assert deeper.zoom == 4 and image_point(deeper, (100, 10)) == (100, 10)
    assert pressed(deeper, "0", (5, 5), size, True) == ViewState()
    assert pressed(ViewState(), "-", (5, 5), size, True).zoom == 1
    corner = ViewState(zoom=4, origin=(96.0, 48.0))  # the bottom-right quarter of a quarter
    assert pressed(corner, "-", (0, 0), size, True).origin == (64.0, 32.0)  # zoomed out: kept inside the image
    pixels = np.zeros((2, 3, 4), np.float32)
    pixels[1, 2, :3] = (0.21586, 1.0, 0.0)  # sRGB 128 is linear 0.21586
    assert readout(pixels, 2, 1) == "(2, 1) linear 0.2159 1 0 · sRGB 128 255 0"
    assert readout(pixels, 3, 1) == ""
