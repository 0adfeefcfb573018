"""sample_volume (the solution) against GL's own 3D sampler (texture() with LINEAR and REPEAT or CLAMP_TO_EDGE), the
third peer beside the oracle: within float32 on both wraps, on 1×1×N, N×1×1, 1×1×1 and general volumes."""

from __future__ import annotations

import numpy as np
import pytest

from autograder.assignments.solid import checks as inputs
from solid_files import GL_VOLUME, SOLUTION  # beside this file
from framework.hookspec import HOOKS
from framework.oracles.expect import EPS32

pytestmark = pytest.mark.gl
# GL's LINEAR on RGBA32F is the spec formula in float32 (measured 3.6e-7 for |p| ≤ 3 on llvmpipe); far from [0, 1]
# GL scales before it wraps, so its weights carry the rounding of u = p·n: 4 ulps of |u| more (1.4e-6 at |p| = 30).
GL_TOLERANCE = 1e-6


@pytest.mark.parametrize("size", [(1, 1, 6), (6, 1, 1), (1, 1, 1), (4, 5, 3), (16, 9, 2)], ids=str)
def test_sample_volume_matches_gl_linear(prober, size):
    vol = inputs.volume(*size, seed=sum(size))
    p = np.concatenate([inputs.volume_points(*size), np.random.default_rng(3).uniform(-40, 40, (300, 3))]).astype(np.float32)
    for wrap, repeat in ((0, True), (1, False)):
        mode = np.full(len(p), wrap, np.float32)
        ours = prober.run(SOLUTION, HOOKS["sample_volume"].call, [p, mode], texture=vol).values
        gl = prober.run(GL_VOLUME, "volume_lookup(u_probe_volume, texgl_arg(0).xyz)", [p], texture=vol,
                        texture_filter="linear", texture_repeat=repeat).values
        bound = GL_TOLERANCE + 4 * EPS32 * np.abs(p * size).max(axis=1)
        excess = np.abs(ours - gl).max(axis=1) - bound
        worst = np.argmax(excess)
        assert excess[worst] <= 0, f"wrap {wrap}: p = {p[worst]}: {ours[worst]} vs GL {gl[worst]}"
