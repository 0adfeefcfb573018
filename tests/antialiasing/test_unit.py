"""The antialiasing unit in the framework: a scene without [antialiasing] is planned and rendered exactly as
before (same plan, same pixels, no resource or pass of the unit); with it, the passes the plan lists, the samples
it counts, and the identities that pin the sub-pixel offsets down (one regular sample = the plain render; adaptive
at (2, 2) = regular 4×4; a constant scene resolves to its colour under every filter)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from framework.hooks import resolver
from framework.features import FEATURES, plan_scene
from framework.plan import PassPlan, make_plan
from framework.plan.types import CORE_PASSES
from framework.scene import load_scene
from framework.scene.schema import Antialiasing

ROOT = Path(__file__).resolve().parents[2]
CHECKER = ROOT / "autograder/assignments/antialiasing/scenes/regular_tent.toml"
OTHER_SCENES = sorted((ROOT / "scenes").glob("0[1-3]_*/*.toml"))


def _small(scene, aa, size=(48, 48)):
    return dataclasses.replace(scene, size=size, antialiasing=aa)


@pytest.fixture(scope="module")
def solution_renderer(gl_context):
    from framework.renderer import Renderer

    return Renderer(gl_context, resolver(solution=True))


WITHOUT_AA = tuple(f for f in FEATURES if f.name != "antialiasing")


def test_scenes_without_the_table_plan_as_before():
    scenes = [load_scene(p) for p in OTHER_SCENES]
    with_unit = [plan_scene(s) for s in scenes]
    without = [make_plan(s, WITHOUT_AA) for s in scenes]
    assert with_unit == without
    assert all(p.passes == CORE_PASSES and p.unit("antialiasing") is None for p in with_unit)
    assert not any("antialiasing" in f for p in with_unit for f in p.features)


@pytest.mark.gl
def test_a_scene_without_the_table_renders_as_before_and_builds_nothing_of_it(gl_context):
    from framework.renderer import Renderer

    scene = _small(load_scene(CHECKER), None)
    r1 = Renderer(gl_context, resolver(solution=True))
    image = r1.render(scene)
    r2 = Renderer(gl_context, resolver(solution=True), units=WITHOUT_AA)
    before = r2.render(scene)
    assert np.array_equal(image.pixels, before.pixels)
    assert r1.resources.built == r2.resources.built
    assert not [k for k in r1.resources.built if k.startswith("aa_")]
    assert "counters" not in image.metadata


def test_the_plan_replaces_surfaces_by_the_units_passes():
    scene = load_scene(CHECKER)
    plan = plan_scene(scene)
    assert plan.passes == (PassPlan("aa_accumulate", "antialiasing"), PassPlan("aa_resolve", "antialiasing"),
                           PassPlan("readback", "core"))
    assert {"antialiasing", "antialiasing:regular", "aa_filter:tent"} <= set(plan.features)
    adaptive = plan_scene(_small(scene, Antialiasing("adaptive", levels=(1, 2))))
    assert [p.kind for p in adaptive.passes] == ["aa_adaptive", "aa_resolve", "readback"]
    msaa = plan_scene(_small(scene, Antialiasing("msaa", 4)))
    assert [p.kind for p in msaa.passes] == ["aa_msaa", "readback"]


@pytest.mark.gl
def test_offsets_and_grids_are_where_the_contract_says(solution_renderer):
    scene = load_scene(CHECKER)
    plain = solution_renderer.render(_small(scene, None))
    one = solution_renderer.render(_small(scene, Antialiasing("regular", 1, "box", 0.5)))
    assert np.array_equal(one.pixels, plain.pixels)  # one sample at the centre, weight 1: the plain render
    assert one.metadata["counters"] == {"samples shaded": 48 * 48, "aa passes": 1}
    regular = solution_renderer.render(_small(scene, Antialiasing("regular", 16, "tent", 1.0)))
    adaptive = solution_renderer.render(_small(scene, Antialiasing("adaptive", 16, "tent", 1.0, levels=(2, 2))))
    assert np.array_equal(regular.pixels, adaptive.pixels)  # level 2's grid is the regular 4×4
    assert adaptive.metadata["counters"]["samples shaded"] == 16 * 48 * 48


@pytest.mark.gl
def test_adaptive_shades_the_next_level_only_where_it_subdivides(solution_renderer):
    scene = load_scene(CHECKER)
    adaptive = solution_renderer.render(_small(scene, Antialiasing("adaptive", threshold=0.1, levels=(1, 2))))
    c = adaptive.metadata["counters"]
    refined = c["aa pixels at level 2"]
    assert 0 < refined < 48 * 48
    assert c["samples shaded"] == 4 * 48 * 48 + 16 * refined
    # where it subdivided, the pixel is the regular 4×4's (same grid, same box); elsewhere its 2×2 samples agree
    regular = solution_renderer.render(_small(scene, Antialiasing("regular", 16, "box", 0.5))).pixels
    same = np.isclose(adaptive.pixels, regular, atol=1e-6).all(axis=-1)
    assert same.sum() >= refined


def test_spread_subdivides_the_four_neighbours_still_at_the_level():
    from framework.features.antialiasing.passes import _spread

    picked = np.zeros((5, 6), bool)
    picked[2, 2] = True  # adaptive_level subdivides this one
    still = np.ones((5, 6), bool)
    still[0, 0] = still[2, 3] = False  # done at another level: stay
    expected = picked.copy()
    expected[1, 2] = expected[3, 2] = expected[2, 1] = True  # (2, 3) is not at the level: not subdivided
    assert np.array_equal(_spread(picked, still, 1), expected)
    assert np.array_equal(_spread(picked, still, 0), picked)
    assert _spread(picked, still, 2).sum() == 13 - 1  # the diamond of radius 2, less (2, 3)


@pytest.mark.gl
def test_recheck_and_spread_catch_pixels_whose_grid_aliases_like_their_neighbours(solution_renderer):
    """On the checker plane, the pixels one decision a level leaves unlike the regular 4×4 are those whose 2×2
    samples and their neighbours' all agree. Deciding again against the refined neighbours' finer samples (recheck)
    or subdividing the neighbours of a subdivided pixel (spread 1) reaches them; recheck with fewer samples."""
    scene = load_scene(CHECKER)
    regular = solution_renderer.render(_small(scene, Antialiasing("regular", 16, "box", 0.5), (64, 64))).pixels
    unlike, refined = {}, {}
    for label, spread, recheck in (("once", 0, False), ("spread", 1, False), ("recheck", 0, True)):
        aa = Antialiasing("adaptive", threshold=0.05, levels=(1, 2), spread=spread, recheck=recheck)
        image = solution_renderer.render(_small(scene, aa, (64, 64)))
        c = image.metadata["counters"]
        unlike[label] = int((~np.isclose(image.pixels, regular, atol=1e-6).all(axis=-1)).sum())
        refined[label] = c["aa pixels at level 2"]
        assert c["samples shaded"] == 4 * 64 * 64 + 16 * refined[label]
        assert c["aa refining rounds at level 1"] >= 2 if recheck else c["aa refining rounds at level 1"] == 1
    assert unlike["once"] > 0 and unlike["spread"] < unlike["once"] and unlike["recheck"] < unlike["once"]
    assert refined["once"] < refined["recheck"] < refined["spread"]


@pytest.mark.gl
@pytest.mark.parametrize("filt,radius", [("box", 1.5), ("tent", 2.0), ("gaussian", 1.5), ("lanczos", 2.0)])
def test_a_constant_image_resolves_to_its_colour(solution_renderer, write_scene, filt, radius):
    path = write_scene(f"""
        size = [24, 16]
        background = [0.2, 0.4, 0.6]
        [antialiasing]
        pattern = "jittered"
        samples = 4
        filter = "{filt}"
        radius = {radius}
        """)
    pixels = solution_renderer.render(load_scene(path)).pixels
    assert np.allclose(pixels[..., :3], [0.2, 0.4, 0.6], atol=2e-6)  # normalised at the borders too


@pytest.mark.gl
def test_msaa_and_supersampling_converge_to_the_edges_closed_form(solution_renderer, gl_context):
    """The slanted edge at 48²: each pixel's covered area in closed form (truth.edge_coverage). A straight edge
    crosses each row of an n×n regular grid once, so the count of each row is off by at most one sample: the pixel
    by at most 1/n; one sample a pixel is off by up to ½; GL's MSAA 4× (coverage samples on geometry edges) and 4×4
    jittered lie in between."""
    from autograder.assignments.antialiasing.bench import slanted_edge
    from framework.features.antialiasing.truth import edge_coverage

    scene = _small(load_scene(ROOT / "scenes/06_antialiasing/slanted_edge.toml"), None)
    area = edge_coverage(*slanted_edge(scene), scene.size)
    err = {}
    for label, aa in (("plain", None), ("regular 64", Antialiasing("regular", 64)),
                      ("jittered 16", Antialiasing("jittered", 16, seed=2)), ("msaa 4", Antialiasing("msaa", 4))):
        if label == "msaa 4" and gl_context.gl.info.get("GL_MAX_SAMPLES", 0) < 4:
            continue  # measured where the context has it (llvmpipe has 4×)
        pixels = solution_renderer.render(dataclasses.replace(scene, antialiasing=aa)).pixels[..., 0]
        err[label] = np.abs(pixels - area)
    assert err["plain"].max() > 0.4 and err["regular 64"].max() <= 1 / 8 + 1e-6
    assert err["regular 64"].mean() < err["jittered 16"].mean() < err["plain"].mean() / 2
    if "msaa 4" in err:
        assert err["msaa 4"].max() < 0.3 and err["msaa 4"].mean() < err["plain"].mean() / 2


@pytest.mark.parametrize("table,phrase", [
    ('pattern = "regular"\nsamples = 15', "not a square"),
    ('pattern = "msaa"\nsamples = 3', "2, 4, 8 or 16"),
    ('pattern = "adaptive"\nlevels = [3, 1]', "min must not exceed max"),
    ('pattern = "adaptive"\nlevels = [0, 2]', "start at min 1"),
    ('pattern = "jittered"\nfilter = "sinc"', "lanczos"),
    ('pattern = "adaptive"\nspread = 3', "spread"),
    ('pattern = "jittered"\nspread = 1', "does not subdivide"),
    ('pattern = "regular"\nsamples = 4\nrecheck = false', "does not subdivide"),
])
def test_bad_tables_are_exit_2_naming_the_key(write_scene, cli_in_process, capsys, table, phrase):
    path = write_scene("size = [8, 8]\n[antialiasing]\n" + table + "\n")
    assert cli_in_process(["render", str(path), "--plan"]) == 2
    err = capsys.readouterr().err
    assert "antialiasing" in err and phrase in err and "Traceback" not in err


def test_a_store_too_large_is_refused(write_scene, cli_in_process, capsys):
    path = write_scene('size = [4096, 4096]\n[antialiasing]\npattern = "random"\nsamples = 64\n')
    assert cli_in_process(["render", str(path), "--plan"]) == 2
    assert "at most" in capsys.readouterr().err


@pytest.mark.gl
def test_a_stub_pattern_renders_magenta(gl_context, tmp_path):
    from framework.hooks import ASSIGNMENTS, SOLUTIONS
    from framework.renderer import Renderer

    (tmp_path / "antialiasing.glsl").write_text((SOLUTIONS / "06_antialiasing/antialiasing.glsl").read_text())
    (tmp_path / "patterns.py").write_text((ASSIGNMENTS / "06_antialiasing/patterns.py").read_text())
    renderer = Renderer(gl_context, resolver(tmp_path))
    scene = load_scene(CHECKER)
    for aa in (Antialiasing("jittered", 4), Antialiasing("adaptive", levels=(1, 2))):
        pixels = renderer.render(_small(scene, aa, (8, 8))).pixels
        assert np.array_equal(pixels[..., :3], np.broadcast_to([1.0, 0.0, 1.0], (8, 8, 3)))


@pytest.mark.gl
def test_tiles_give_each_pixel_of_a_tile_its_own_pattern(solution_renderer):
    """tile = 2, one jittered sample a pixel, on the slanted edge: each pixel is 1 or 0 as its class's position
    (the hook's pattern for 4 pixels) falls on the plane or not, so the render is predicted pixel by pixel."""
    from autograder.assignments.antialiasing.bench import slanted_edge
    from framework.hooks import SOLUTIONS, load_python

    scene = _small(load_scene(ROOT / "scenes/06_antialiasing/slanted_edge.toml"), Antialiasing("jittered", 1, seed=9,
                                                                                                tile=2), (24, 24))
    image = solution_renderer.render(scene)
    pos = load_python(SOLUTIONS / "06_antialiasing/patterns.py").jittered_pattern(1, 4, 9)[:, 0]  # (4, 2)
    p0, n = slanted_edge(scene)
    y, x = np.mgrid[0:24, 0:24]
    sample = np.stack([x, y], -1) + pos[(y % 2) * 2 + x % 2]
    side = (sample - p0) @ n
    expected = (side > 0).astype(np.float32)[::-1]  # rows top first
    clear = np.abs(side[::-1]) > 1e-4  # away from the edge itself, where float32 rounding decides
    assert np.array_equal(image.pixels[..., 0][clear], expected[clear])
    assert image.metadata["counters"] == {"samples shaded": 24 * 24, "aa passes": 4}
    assert len({tuple(p) for p in pos}) == 4
