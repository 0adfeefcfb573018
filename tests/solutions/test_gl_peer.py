"""The reconstruction solutions against GL's own sampler, a third, independent peer (DESIGN.md): the
solution's sample_bilinear against GL_LINEAR and sample_nearest against GL_NEAREST, on an RGBA32F texture
(no 8-bit fixed point in the way), in REPEAT and CLAMP_TO_EDGE.

Nearest is compared for equality on inputs away from texel boundaries only: exactly at a boundary, or
within float32 rounding of one, the spec lets the implementation pick either texel (⌊u⌋ of a rounded u),
and GL and the hook may round differently. Those inputs are dropped here (they are checked against the
oracle's either-texel range in test_reconstruction.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from solution_probes import run_hook, st_inputs, texel_image

from framework.hookspec import WRAP_MODES

pytestmark = pytest.mark.gl

GL_PIECE = Path(__file__).resolve().parent / "gl_sampler.glsl"
GL_CALL = "sampler_lookup(u_probe_texture, texgl_arg(0).xy)"
LINEAR_TOLERANCE = 1e-4
SIZES = [(5, 4), (16, 16), (2, 7), (64, 32)]
# The solution wraps st first (fract(s)·w), as llvmpipe does for non-power-of-two sizes, so they agree on every st
# of st_inputs (to 1e4): 6e-8 at 1000×1 (0.86 before issue 12's fix, when it scaled first), 2.1e-5 at 64×32 REPEAT,
# where llvmpipe's s·w is exact (a power of two) and fract(s) of a small negative s rounds by up to ulp(1)·w.
# CLAMP agrees to 1.2e-7 everywhere. Measured on llvmpipe.


def _gl(prober, img, st, filter_, wrap):
    return prober.run(GL_PIECE, GL_CALL, [st], texture=img, texture_filter=filter_,
                      texture_repeat=(wrap == "repeat")).values


def _away_from_boundaries(st, w, h, margin_ulps=8):
    x = st.astype(np.float64) * np.array([w, h])
    d = np.abs(x - np.round(x))
    return np.all(d > margin_ulps * np.spacing(np.abs(x).astype(np.float32)).astype(np.float64) + 1e-6, axis=1)


@pytest.mark.parametrize("wrap", WRAP_MODES)
def test_bilinear_agrees_with_gl_linear(prober, wrap):
    for w, h in SIZES:
        img = texel_image(w, h, seed=w * h)
        st = st_inputs(w, h)
        ours = run_hook(prober, "sample_bilinear", [st, np.full(len(st), WRAP_MODES[wrap])], texture=img).values
        gl = _gl(prober, img, st, "linear", wrap)
        diff = np.abs(ours - gl).max()
        assert diff <= LINEAR_TOLERANCE, f"{w}x{h} {wrap}: max |solution − GL_LINEAR| = {diff:.3g}"


@pytest.mark.parametrize("wrap", WRAP_MODES)
def test_nearest_is_gl_nearest(prober, wrap):
    for w, h in SIZES:
        img = texel_image(w, h, seed=w + h)
        st = st_inputs(w, h, boundaries=False)
        st = st[_away_from_boundaries(st, w, h)]
        ours = run_hook(prober, "sample_nearest", [st, np.full(len(st), WRAP_MODES[wrap])], texture=img).values
        gl = _gl(prober, img, st, "nearest", wrap)
        bad = np.flatnonzero(np.any(ours != gl, axis=1))
        assert len(bad) == 0, f"{w}x{h} {wrap}: {len(bad)} of {len(st)} differ, first at st = {st[bad[0]]}"
