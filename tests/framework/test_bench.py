"""`texgl bench`: its structure, that --quick runs, and that the READMEs' bench blocks are current by their sources'
digests (behaviour only: tests never assert timings)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from framework import strict_json
from framework.bench import feature_cost, pareto, readmes
from framework.bench.cases import CASES, SCENES, Case, load
from framework.bench.methods import METHODS, QUICK_METHODS
from framework.cli import main
from framework.features import plan_scene
from framework.scene.schema import FILTERS

ROOT = Path(__file__).resolve().parents[2]


def test_pareto_front_keeps_only_the_undominated():
    points = [(1.0, 0.5), (2.0, 0.2), (3.0, 0.3), (4.0, 0.1), (1.0, 0.6), (2.0, 0.2)]
    assert pareto.front(points) == [True, True, False, True, False, True]


def test_every_reconstruction_and_prefiltering_filter_is_a_method():
    assert {m.filter for m in METHODS} == set(FILTERS) - {"tiling"}  # tiling is 01's mapping, not a filter
    assert set(QUICK_METHODS) <= {m.filter for m in METHODS}


def test_unused_features_switch_on_in_the_plan_and_used_ones_are_left_alone():
    teapot = plan_scene(load(CASES[2], (64, 64)))  # gl_trilinear: mipmaps built, no hooks
    assert feature_cost.UNUSED["mip pyramid built"](teapot) is None
    biased = feature_cost.UNUSED["LOD-bias variant"](teapot)
    assert ("TEXGL_LOD_BIAS", "1") in biased.programs[0].defines
    linked = feature_cost.UNUSED["03 hooks linked"](teapot)
    assert "hooks/prefilter.glsl" in linked.programs[0].pieces and linked.programs[0].pieces[-1] == "surface_main.glsl"
    plane = plan_scene(load(CASES[0], (64, 64)))  # 03's trilinear: its own hooks, no GL sampling
    assert feature_cost.UNUSED["03 hooks linked"](plane) is None
    assert feature_cost.UNUSED["LOD-bias variant"](plane) is None
    nearest = plan_scene(load(Case("n", SCENES / "plane_zone_nearest.toml"), (64, 64)))
    assert feature_cost.UNUSED["mip pyramid built"](nearest).textures[0].mipmaps


def test_the_readme_block_is_replaced_or_appended():
    new = "<!-- bench:begin sources=ab12 -->\ntable\n<!-- bench:end -->"
    appended = readmes.with_block("# title\n", new)
    assert appended == f"# title\n\n{new}\n" and readmes.recorded(appended) == "ab12"
    replaced = readmes.with_block(appended.replace("table", "old"), new.replace("ab12", "cd34"))
    assert readmes.recorded(replaced) == "cd34" and "old" not in replaced and replaced.count("bench:begin") == 1


def test_the_bench_block_is_current_and_only_in_docs():
    """Stale when a source of the figures changed (the bench, the render code, a solution, a scene): run
    `texgl bench --update-readmes` and commit what it writes. The handouts (the students') carry no block."""
    current = readmes.digest()
    stale = [p.relative_to(ROOT).as_posix() for p in readmes.readmes() if readmes.recorded(p.read_text()) != current]
    assert not stale, f"bench block stale or missing in {stale}: run texgl bench --update-readmes"
    assert readmes.CHART.is_file() and readmes.JSON.is_file()
    handouts = [ROOT / "README.md", *ROOT.glob("solutions/*/README*.md"), *ROOT.glob("assignments/*/README*.md")]
    assert [p for p in handouts if "bench:begin" in p.read_text()] == []
    strict_json.loads(readmes.JSON.read_text())  # RFC 8259: no NaN, no Infinity


@pytest.mark.gl
def test_quick_bench_writes_its_tables_json_and_chart(tmp_path):
    argv = [sys.executable, "-m", "framework.cli", "bench", "--quick", "--size", "64x64", "--out", str(tmp_path)]
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stderr
    result = strict_json.loads((tmp_path / "bench.json").read_text())
    assert [c["name"] for c in result["cases"]] == [c.name for c in CASES]
    for case in result["cases"]:
        assert [r["method"] for r in case["methods"]] == list(QUICK_METHODS)
        assert all(r["rms"] >= 0 and r["max"] >= r["rms"] * 0.999 and r["ms"] > 0 for r in case["methods"])
        assert any(r["pareto"] for r in case["methods"]) and isinstance(case["resolved"], bool)
        assert case["truth_ss"] == (8 if case["truth_kind"] == "float64 supersampled" else 4)  # the CPU's: 2·ss
        assert next(r for r in case["methods"] if r["method"] == "gl_linear")["x_gl_linear"] == 1.0
    for case in result["features"]:
        assert all(u["same_image"] for u in case["unused"]), case  # switching an unused feature on changes nothing
    assert "| method | by | RMS |" in done.stdout and "What a feature costs" in done.stdout
    bump = {r["derivatives"]: r for r in result["bump"]["rows"]}  # 04_bump's rows: both ways, against finer heights
    assert set(bump) == {"precomputed", "on_the_fly"} and all(r["ratio"] > 0 and r["rms"] >= 0 for r in bump.values())
    assert [r["frame"] for r in result["environment"][0]["rows"]] == ["reflection, capture cached",
                                                                      "reflection, capture every frame"]
    assert (tmp_path / "bench.md").read_text().strip() == done.stdout.strip()
    assert (tmp_path / "pareto.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.gl
def test_scene_times_print_a_table_and_json():
    argv = [sys.executable, "benchmarks/bench_scenes.py", "--runs", "7", "--contexts", "1", "--size", "64x64"]
    done = subprocess.run([*argv, "scenes/obj_tetrahedron.toml"], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert "| bare quad |" in done.stdout and "| obj_tetrahedron |" in done.stdout
    done = subprocess.run([*argv, "--json", "scenes/obj_tetrahedron.toml"], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["scenes"]["bare quad"]["ratio"] == 1.0 and result["size"] == [64, 64]
    assert result["scenes"]["obj_tetrahedron"]["built"]["program"] == 1


def test_bench_refuses_too_few_runs_and_a_file_for_out(capsys, tmp_path):
    assert main(["bench", "--runs", "3"]) == 2
    assert "--runs" in capsys.readouterr().err
    (tmp_path / "f").write_text("")
    assert main(["bench", "--out", str(tmp_path / "f")]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "folder" in err and "Traceback" not in err


CHECKER_FROM_ABOVE = """
size = [{n}, {n}]
background = [0.2, 0.3, 0.4]
[camera]
type = "orthographic"
eye = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
height = {height}
[[objects]]
shape = "plane"
[objects.material]
shading = "unlit"
[objects.material.texture]
procedural = "checker"
params = {{ size = 64, squares = 8 }}
"""


@pytest.mark.parametrize("n,expected", [(8, "squares"), (4, "grey"), (5, "fractions")])
def test_the_exact_truth_box_filters_the_checker_exactly(write_scene, n, expected):
    """Seen from above, the 2×2 plane fills the view: at 8² pixels each pixel is one square (0 or 1: colour_a,
    white, in the image's top-left corner, which is the view's), at 4² each covers 2×2 squares (½ exactly), at 5²
    a pixel covers 1.6² squares (its black area counted square by square); beyond the plane, the background."""
    from framework.bench import analytic
    from framework.scene import load_scene

    scene = load_scene(write_scene(CHECKER_FROM_ABOVE.format(n=n, height=2.0)))
    assert analytic.is_checker_plane(scene)
    rgb, rounding = analytic.checker_plane(scene, (n, n))
    assert rounding < 1e-12
    rows, cols = np.mgrid[:n, :n]
    if expected == "grey":
        assert np.allclose(rgb, 0.5, atol=1e-12)
    elif expected == "squares":
        assert np.allclose(rgb[..., 0], np.where((rows + cols) % 2 == 0, 1.0, 0.0), atol=1e-12)
    else:  # pixel [c, c + 1.6) × [r, r + 1.6) in squares (the image's top-left square white): its white area
        edges = np.arange(n + 1) * 8 / n
        def white_fraction(r: int, c: int) -> float:
            area = 0.0
            for i in range(8):
                for j in range(8):
                    dx = max(0.0, min(edges[c + 1], j + 1) - max(edges[c], j))
                    dy = max(0.0, min(edges[r + 1], i + 1) - max(edges[r], i))
                    area += dx * dy * ((i + j) % 2 == 0)
            return area / 1.6**2
        expected_rgb = np.array([[white_fraction(r, c) for c in range(n)] for r in range(n)])
        assert np.allclose(rgb[..., 0], expected_rgb, atol=1e-12)
    wide = load_scene(write_scene(CHECKER_FROM_ABOVE.format(n=n, height=4.0), "wide.toml"))
    rgb, _ = analytic.checker_plane(wide, (n, n))
    assert np.allclose(rgb[0, 0], [0.2, 0.3, 0.4]) and np.allclose(rgb[n // 2, n // 2], rgb[n // 2, n // 2][0])


def test_the_pixel_areas_match_sutherland_hodgman():
    """coverage.py's edge integrals against 06's polygon clipping (framework/features/antialiasing/coverage.py),
    pixel by pixel, for convex polygons of both orientations, partly off the image."""
    from framework.bench.coverage import area_inside_pixels
    from framework.features.antialiasing import coverage as clipping

    rng = np.random.default_rng(5)
    w, h = 9, 7
    polygons = []
    for k in range(12):
        angles = np.sort(rng.uniform(0, 2 * np.pi, 5))[:: 1 if k % 2 else -1]
        polygons.append(rng.uniform(-2, 10, 2) + rng.uniform(0.3, 5) * np.stack([np.cos(angles), np.sin(angles)], 1))
    polygons = np.array(polygons)
    weights = rng.uniform(0.5, 2.0, len(polygons))
    got = area_inside_pixels(polygons, weights, (w, h))
    expected = np.zeros((h, w))
    for poly, weight in zip(polygons, weights):
        ccw = clipping.counter_clockwise([tuple(p) for p in poly])
        for r in range(h):
            for c in range(w):
                square = [(c, r), (c + 1, r), (c + 1, r + 1), (c, r + 1)]
                part = clipping.clip(ccw, square)
                expected[r, c] += weight * (clipping.area(part) if len(part) >= 3 else 0.0)
    assert np.abs(got - expected).max() < 1e-12


@pytest.mark.gl
def test_the_truths_are_independent_and_estimate_their_error(renderer):
    """The grazing plane at 64²: the exact truth and GL_LINEAR's differ by GL_LINEAR's blur of the squares' edges and
    the supersampling's aliasing near the horizon, not by a mapping, a flip or a parity (0.5); the zone plate's
    float64 truth agrees with GL_LINEAR's supersampled one, and its error estimate is about its distance to a
    truth with 4 times the samples; the teapot's truth is GL's, so its stars are unresolved."""
    from framework.bench import analytic
    from framework.bench.truth import ground_truth, resolved

    checker = ground_truth(renderer, load(CASES[0], (64, 64)), (64, 64), 4)
    assert checker.kind == "exact" and checker.independent and checker.error < 1e-12
    assert 0.01 < checker.supersampled_rms < 0.1
    zone = load(CASES[1], (64, 64))
    truth = ground_truth(renderer, zone, (64, 64), 2)
    finer, _ = analytic.textured_plane(zone, (64, 64), 8, seed=3)
    distance = float(np.sqrt(np.mean((truth.rgb - finer) ** 2)))
    assert truth.kind == "float64 supersampled" and truth.supersampled_rms < 0.1
    assert 0.5 * distance < truth.error < 2.0 * distance
    teapot = ground_truth(renderer, load(CASES[2], (64, 64)), (64, 64), 2)
    assert not teapot.independent and not resolved(teapot, [1.0])
    assert resolved(checker, [1e-11]) and not resolved(truth, [5 * truth.error])


def test_the_bootstrap_interval_holds_the_median_and_narrows_with_pairs():
    from framework.bench.timing import bootstrap_median

    rng = np.random.default_rng(2)
    few, many = list(rng.normal(1.0, 0.05, 10)), list(rng.normal(1.0, 0.05, 250))
    for values in (few, many):
        lo, hi = bootstrap_median(values)
        assert lo <= float(np.median(values)) <= hi
    (lo_few, hi_few), (lo_many, hi_many) = bootstrap_median(few), bootstrap_median(many)
    assert hi_many - lo_many < 0.5 * (hi_few - lo_few) and lo_many < 1.0 < hi_many


def test_pairs_go_on_in_batches_until_the_interval_is_within_its_half_width_or_the_cap():
    """Synthetic timings (no clock read): a steady ratio settles on its first pairs, a noisy one takes batches to
    the cap of pairs, a key not to settle keeps its first pairs, and a time cap ends the batches early."""
    from framework.bench.timing import Stopping, pairs_until, ratio

    rng = np.random.default_rng(5)
    spread = {"steady": 0.01, "noisy": 0.5, "used": 0.5}
    def pair(key, index):
        return 1.0, 1.0 + spread[key] * rng.standard_normal()
    stop = Stopping(first=15, batch=6, max_pairs=45, half_width=0.05)
    base, ratios = pairs_until(pair, list(spread), {"steady", "noisy"}, stop)
    assert {k: len(v) for k, v in ratios.items()} == {"steady": 15, "noisy": 45, "used": 15}
    assert ratio(ratios["steady"]).half_width <= 0.05 < ratio(ratios["noisy"]).half_width
    assert len(base) == 15 + 45 + 15
    _, more = pairs_until(lambda k, i: (1.0, 1.0 + 0.1 * rng.standard_normal()), ["a"], {"a"}, stop)
    assert 15 < len(more["a"]) < 45 and ratio(more["a"]).half_width <= 0.05  # settled by a batch before the cap
    assert ratio(more["a"][:-6]).half_width > 0.05  # and not before it
    ticks = iter(range(1000))
    _, capped = pairs_until(pair, ["noisy"], {"noisy"}, Stopping(15, 6, 45, 0.05, max_seconds=1.5),
                            clock=lambda: float(next(ticks)))
    assert len(capped["noisy"]) == 15 + 6  # the clock passed 1.5 s after the first batch of 6


@pytest.mark.parametrize("ci, expected", [((0.98, 1.03), "within_noise"), ((1.01, 1.04), "above"),
                                          ((0.90, 0.97), "below"), ((0.93, 1.08), "unresolved"),
                                          ((1.06, 1.40), "above"), ((0.97, 1.051), "unresolved")])
def test_the_verdict_is_read_from_the_interval(ci, expected):
    assert feature_cost.verdict({"ratio": 1.0, "ci": list(ci)}) == expected


def test_the_adaptive_ratios_bound_what_the_truths_error_can_move():
    """against_uniform on synthetic images: a truth moved by noise of RMS ε moves each error ratio by at most the
    bound it states; an image equal to the 4×4 has ratio 1 exactly and nothing to resolve."""
    from autograder.assignments.antialiasing.bench import against_uniform

    rng = np.random.default_rng(3)
    truth = rng.random((32, 32, 3))
    uniform = truth + 0.05 * rng.standard_normal(truth.shape)
    near = uniform.copy()
    near[:4] += 0.02 * rng.standard_normal(near[:4].shape)
    images = {"regular 16": (uniform, 16.0), "adaptive (1, 2)": (near, 7.0), "adaptive (1, 2), once": (uniform, 6.0)}
    exact = {r["method"]: r for r in against_uniform(images, truth, 0.0, (32, 32))["rows"]}
    for scale in (1e-3, 1e-2):
        noise = rng.standard_normal(truth.shape)
        noise *= scale / np.sqrt(np.mean(noise ** 2))
        table = against_uniform(images, truth + noise, scale, (32, 32))
        rows = {r["method"]: r for r in table["rows"]}
        moved = abs(rows["adaptive (1, 2)"]["rms_ratio"] - exact["adaptive (1, 2)"]["rms_ratio"])
        assert 0 < moved <= rows["adaptive (1, 2)"]["ratio_bound"] * 1.01  # first order in ε: a hair of slack
        same = rows["adaptive (1, 2), once"]
        assert same["rms_ratio"] == 1.0 and same["unlike"] == 0 and same["ratio_bound"] == 0 and same["ratio_resolved"]
    assert rows["adaptive (1, 2)"]["unlike"] == 4 * 32 and rows["adaptive (1, 2)"]["samples_ratio"] == 7 / 16


def test_a_textured_planes_truth_is_cached_by_what_it_depends_on(tmp_path, monkeypatch):
    """The second call reads what the first computed; another size or sample count is another entry."""
    from framework.bench import analytic, truth

    monkeypatch.setattr(truth, "CACHE", tmp_path)
    zone = load(CASES[1], (8, 8))
    first = truth.textured_plane(zone, (8, 8), 2)
    monkeypatch.setattr(analytic, "textured_plane", lambda *a, **k: pytest.fail("computed again"))
    again = truth.textured_plane(zone, (8, 8), 2)
    assert np.array_equal(first[0], again[0]) and first[1] == again[1] and len(list(tmp_path.iterdir())) == 1
    assert len({truth._digest(zone, (8, 8), 2), truth._digest(zone, (8, 6), 2), truth._digest(zone, (8, 8), 4)}) == 3
