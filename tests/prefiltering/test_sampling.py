"""The sampling hooks on the GL device: trilinear against GL's own textureLod (LINEAR_MIPMAP_LINEAR on RGBA32F,
at given λ: GL's level blend against the hook's), nearest-mip, the RIP map and the summed-area table against the float64 oracles."""

from __future__ import annotations

import numpy as np
import pytest

from autograder.expect import judge
from framework.gpu.prefiltered import level_sizes, rip_atlas
from framework.hookspec import HOOKS
from autograder.assignments.prefiltering import oracle

pytestmark = pytest.mark.gl


def image(w, h, seed=0):
    return np.random.default_rng(seed).random((h, w, 4), dtype=np.float32)


def gl_pyramid(gl, img):
    """GL's own pyramid of img (the probe texture gets exactly this one), read back."""
    h, w = img.shape[:2]
    tex = gl.texture((w, h), 4, np.ascontiguousarray(img).tobytes(), dtype="f4")
    tex.build_mipmaps()
    levels = [np.frombuffer(tex.read(level=k), np.float32).reshape(sh, sw, 4) for k, (sw, sh) in
              enumerate(level_sizes(w, h))]
    tex.release()
    return levels


def judged(name, exp, got) -> str:
    """'' when the judge accepts every row, else its message (naming the mistake an output matches)."""
    v = judge(name, exp, got.values, got.not_implemented, {})
    return "" if v.passed else v.message


def lookups(n, q, seed=0):
    rng = np.random.default_rng(seed)
    st = rng.uniform(-2.0, 3.0, size=(n, 2))
    lam = rng.uniform(-1.0, q + 1.0, size=n)
    lam[:40] = np.repeat(np.arange(q + 1), 40 // (q + 1) + 1)[:40]  # integer levels exactly
    return st.astype(np.float32), lam.astype(np.float32)


def sample(prober, glsl, name, img, st, lam, wrap):
    return prober.run(glsl, HOOKS[name].call, [st, lam, np.full(len(st), wrap, np.float32)], texture=img,
                      texture_mipmaps=True)


@pytest.mark.parametrize("w,h", [(64, 64), (128, 32)])
def test_trilinear_matches_gl_texture_lod(prober, glsl, w, h):
    img = image(w, h, 1)
    q = len(level_sizes(w, h)) - 1
    st, lam = lookups(3000, q)
    ours = sample(prober, glsl, "sample_trilinear", img, st, lam, 0)
    assert ours.implemented
    # GL's own level blend at fractional λ (LINEAR_MIPMAP_LINEAR) against the hook's blend of two levels
    # (each GL's LINEAR within one level: prefilter_support.glsl, under LINEAR_MIPMAP_NEAREST)
    theirs = prober.run(glsl, "textureLod(u_probe_texture, texgl_arg(0).xy, texgl_arg(1).x)", [st, lam],
                        texture=img, texture_mipmaps=True, texture_filter="trilinear")
    diff = np.abs(ours.values - theirs.values).max()
    assert diff <= 1e-4, judged("sample_trilinear", oracle.sampler_expectation(
        gl_pyramid(prober.gl, img), st.astype(np.float64), lam.astype(np.float64), 0, "sample_trilinear", 1e-4), ours)


@pytest.mark.parametrize("name", ["sample_trilinear", "sample_mip_nearest"])
@pytest.mark.parametrize("wrap", [0, 1])
def test_mip_samplers_match_the_oracle(prober, glsl, name, wrap):
    img = image(32, 16, 2)
    levels = gl_pyramid(prober.gl, img)
    st, lam = lookups(2000, len(levels) - 1, seed=3)
    got = sample(prober, glsl, name, img, st, lam, wrap)
    assert got.implemented
    exp = oracle.sampler_expectation(levels, st.astype(np.float64), lam.astype(np.float64), wrap, name, 1e-4)
    assert judged(name, exp, got) == ""


@pytest.mark.parametrize("wrap", [0, 1])
def test_rip_map_lookup_matches_the_oracle(prober, glsl, solution, wrap):
    w, h = 32, 16
    img = image(w, h, 4)
    rip = solution.build_rip_map(img)
    rng = np.random.default_rng(5)
    n = 800
    st = rng.uniform(-1, 2, (n, 2))
    # axis-aligned footprints: u and v scales apart, from magnification to beyond the last level
    su, sv = 2.0 ** rng.uniform(-2, 7, n) / w, 2.0 ** rng.uniform(-2, 6, n) / h
    dx = np.column_stack([su, np.zeros(n)]) * rng.choice([-1, 1], (n, 1))
    dy = np.column_stack([np.zeros(n), sv])
    st, dx, dy = (a.astype(np.float32) for a in (st, dx, dy))
    a2 = np.column_stack([np.full(n, wrap), np.full(n, w), np.full(n, h)]).astype(np.float32)
    got = prober.run(glsl, HOOKS["sample_rip"].call, [st, np.hstack([dx, dy]), a2], texture=rip_atlas(rip, w, h))
    assert got.implemented
    exp = oracle.sample_rip(rip, st.astype(np.float64), dx.astype(np.float64), dy.astype(np.float64), wrap)
    err = np.abs(got.values - exp).max(axis=1)
    assert err.max() <= 1e-4, f"sample_rip: {int((err > 1e-4).sum())} of {n} differ, worst {err.max():.3g} at st={st[err.argmax()]}"


def test_sat_box_is_the_box_average(prober, glsl, solution):
    w, h = 48, 40
    img = image(w, h, 6)
    table, scale = solution.build_sat(img)
    assert table.dtype == np.uint64 and table.shape == (h + 1, w + 1, 4)
    rng = np.random.default_rng(7)
    lo = np.column_stack([rng.integers(0, w, 1500), rng.integers(0, h, 1500)])
    hi = np.column_stack([rng.integers(lo[:, 0] + 1, w + 1), rng.integers(lo[:, 1] + 1, h + 1)])
    args = [np.hstack([lo, hi]).astype(np.float32), np.tile(scale, (1500, 1))]
    got = prober.run(glsl, HOOKS["sat_box"].call, args, texture=table)
    assert got.implemented
    assert judged("sat_box", oracle.sat_box_expectation(img, lo, hi, 1e-4, table, scale), got) == ""


@pytest.mark.parametrize("wrap", [0, 1])
def test_sample_sat_matches_the_oracle(prober, glsl, solution, wrap):
    w, h = 40, 24
    img = image(w, h, 8)
    table, scale = solution.build_sat(img)
    st, dx, dy = oracle.sat_footprints(w, h, n=1500, seed=9)  # away from the snapped corners' rounding points
    args = [st, np.hstack([dx, dy]), np.full(len(st), wrap, np.float32), np.tile(scale, (len(st), 1))]
    got = prober.run(glsl, HOOKS["sample_sat"].call, args, texture=table)
    assert got.implemented
    exp = oracle.sample_sat(img, st.astype(np.float64), dx.astype(np.float64), dy.astype(np.float64), wrap)
    err = np.abs(got.values - exp).max(axis=1)
    assert err.max() <= 1e-4, f"sample_sat: {int((err > 1e-4).sum())} of {len(st)} differ, worst {err.max():.3g}"
