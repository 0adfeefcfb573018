"""Area sampling (framework/features/antialiasing/coverage.py): the slides' example pixel (40 % / 27 % / 33 %),
occlusion front to back, the slanted edge against its closed form, and the exact truth the bench uses."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from framework.features.antialiasing import coverage
from framework.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
PIXEL = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
RED, GREEN, BLUE = np.eye(3)


def _rotated(poly, degrees: float, centre=(0.5, 0.5)):
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    cx, cy = centre
    return [(cx + c * (x - cx) - s * (y - cy), cy + s * (x - cx) + c * (y - cy)) for x, y in poly]


def test_the_slides_example_pixel():
    """Slides "Échantillonnage par zone": a pixel 40 % one object, 27 % a nearer one, 33 % the background, is
    0.40·c₁ + 0.27·c₂ + 0.33·c_background. Here the nearer (green) strip hides part of the red one, and both reach
    far outside the pixel, so the figures need clipping and occlusion."""
    green = [(0.40, -1.0), (0.67, -1.0), (0.67, 2.0), (0.40, 2.0)]  # in front: 0.27 of the pixel
    red = [(-1.0, -1.0), (0.67, -1.0), (0.67, 2.0), (-1.0, 2.0)]  # behind: 0.67, of which 0.27 hidden
    assert np.allclose(coverage.pixel_colour(PIXEL, [green, red], [GREEN, RED], BLUE), [0.40, 0.27, 0.33],
                       atol=1e-12)
    # the other order: red in front covers 0.67, green is all hidden
    assert np.allclose(coverage.pixel_colour(PIXEL, [red, green], [RED, GREEN], BLUE), [0.67, 0.0, 0.33], atol=1e-12)


def test_clipping_slanted_and_crossing_polygons():
    """A triangle clipped to the pixel (area by hand) and two crossing strips (the union counted once)."""
    triangle = [(-1.0, 0.0), (1.5, 0.0), (-1.0, 2.5)]  # x + y ≤ 1.5: the pixel less its corner, ½·0.5²
    assert coverage.area(coverage.clip(triangle, PIXEL)) == pytest.approx(0.875, abs=1e-12)
    half = [(-1.0, 2.0), (2.0, -1.0), (2.0, 2.0)][::-1]  # x + y ≥ 1, given clockwise
    assert coverage.area(coverage.clip(coverage.counter_clockwise(half), PIXEL)) == pytest.approx(0.5, abs=1e-12)
    strip = [(-1.0, 0.4), (2.0, 0.4), (2.0, 0.6), (-1.0, 0.6)]  # 0.2 of the pixel
    cross = _rotated(strip, 90.0)
    white = np.ones(3)
    assert np.allclose(coverage.pixel_colour(PIXEL, [strip, cross], [white, white], np.zeros(3)),
                       0.2 + 0.2 - 0.04, atol=1e-12)  # the 0.2 × 0.2 square where they cross, once
    oblique = _rotated(strip, 30.0)  # crossing at 30°: their common parallelogram is 0.2²/sin 30°
    assert np.allclose(coverage.pixel_colour(PIXEL, [strip, oblique], [white, white], np.zeros(3)),
                       0.2 + coverage.area(coverage.clip(oblique, PIXEL)) - 0.04 / 0.5, atol=1e-12)


def test_the_slanted_edge_is_its_closed_form():
    from autograder.assignments.antialiasing.bench import slanted_edge
    from framework.features.antialiasing.truth import edge_coverage

    scene = dataclasses.replace(load_scene(ROOT / "scenes/06_antialiasing/slanted_edge.toml"), size=(48, 40),
                                antialiasing=None)
    area = coverage.image(scene)
    assert np.abs(area - edge_coverage(*slanted_edge(scene), scene.size)[..., None]).max() < 1e-12
    assert ((area > 0.01) & (area < 0.99)).any() and area.max() == pytest.approx(1.0)


def test_scenes_it_does_not_apply_to_are_refused():
    checker = load_scene(ROOT / "scenes/06_antialiasing/checker_plane.toml")
    assert not coverage.applies(checker) and coverage.applies(load_scene(ROOT / "scenes/06_antialiasing/star.toml"))
    with pytest.raises(ValueError, match="flat-coloured"):
        coverage.image(checker)


def test_the_star_truth_is_area_sampling_and_the_jittered_one_agrees(monkeypatch, tmp_path):
    """The box truth of a flat-coloured scene is exact (area sampling, error 0, cached like the others); the
    jittered evaluation the other filters use agrees with it to about its own estimated error, and that estimate
    shrinks with the strata."""
    from framework.features.antialiasing import truth

    monkeypatch.setattr(truth, "CACHE", tmp_path)
    scene = dataclasses.replace(load_scene(ROOT / "scenes/06_antialiasing/star.toml"), size=(40, 40),
                                antialiasing=None)
    [(exact, error)] = truth.ground_truth(scene, [("box", 0.5)])
    assert np.array_equal(exact, coverage.image(scene)) and error == 0.0 and len(list(tmp_path.iterdir())) == 1
    (coarse, coarse_error), = truth.jittered(scene, [("box", 0.5)], 6)
    (fine, fine_error), = truth.jittered(scene, [("box", 0.5)], 16)
    for rgb, estimate in ((coarse[::-1], coarse_error), (fine[::-1], fine_error)):
        actual = float(np.sqrt(np.mean((rgb - exact) ** 2)))
        assert 0.3 * estimate < actual < 3.0 * estimate
    assert fine_error < 0.5 * coarse_error


def test_the_truth_cache_key_holds_what_the_truth_depends_on(monkeypatch):
    """A cached truth is found again only for the same scene at the same size, strata, filters and code: the
    filters' weights (the oracle's) and the camera included."""
    import inspect

    from framework import camera
    from framework.features.antialiasing import truth
    from autograder.assignments.antialiasing import oracle

    scene = load_scene(ROOT / "scenes" / "06_antialiasing" / "checker_plane.toml")
    key = truth._digest(scene, (64, 32), (("box", 0.5),))
    assert key == truth._digest(scene, (64, 32), (("box", 0.5),))
    assert len({key, truth._digest(dataclasses.replace(scene, size=(128, 128)), (64, 32), (("box", 0.5),)),
                truth._digest(scene, (32, 32), (("box", 0.5),)), truth._digest(scene, (64, 32), (("tent", 1.0),))}) == 4
    source = inspect.getsource
    for module in (oracle, camera):  # an edit of either makes another key
        monkeypatch.setattr(inspect, "getsource", lambda m, module=module: source(m) + ("#" if m is module else ""))
        assert truth._digest(scene, (64, 32), (("box", 0.5),)) != key
        monkeypatch.setattr(inspect, "getsource", source)
