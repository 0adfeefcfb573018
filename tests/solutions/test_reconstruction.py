"""02_reconstruction's hooks against their float64 oracles through the Prober: every wrap mode, texel
centres and boundaries, outside [0, 1] on both sides, negative and large coordinates; and the same probes
on alternative correct implementations (alternatives/)."""

from __future__ import annotations

import functools

import numpy as np
import pytest
from solution_probes import ALTERNATIVES, check, hook_file, run_hook, st_inputs, texel_image

from framework.hookspec import WRAP_MODES
from autograder.assignments.reconstruction import oracle

pytestmark = pytest.mark.gl

FILES = {"solution": hook_file("sample_bilinear")} | {
    p.stem: p for p in sorted(ALTERNATIVES.glob("reconstruction_*.glsl"))}
SAMPLERS = ["sample_nearest", "sample_bilinear", "sample_hermite"]
SIZES = [(5, 4), (1, 1), (2, 7), (16, 16)]


@pytest.mark.parametrize("source", FILES)
@pytest.mark.parametrize("wrap", WRAP_MODES)
def test_wrap_texel_is_exact(prober, source, wrap):
    i = np.stack(np.meshgrid(np.arange(-1000, 1001, 7), np.arange(-40, 41)), -1).reshape(-1, 2).astype(float)
    i = np.concatenate([i, [[-(2**20), 2**20], [-1, -1], [0, 0]]])
    for n0, n1 in [(1, 1), (2, 3), (5, 7), (17, 16), (1024, 1)]:
        n = np.tile([n0, n1], (len(i), 1)).astype(float)
        mode = np.full(len(i), WRAP_MODES[wrap], float)
        res = run_hook(prober, "wrap_texel", [i, n, mode], file=FILES[source])
        check(oracle.expect_wrap_texel(i, n, wrap), res.values, np.concatenate([i, n], 1), f"{source}: wrap_texel")


@pytest.mark.parametrize("source", FILES)
@pytest.mark.parametrize("wrap", WRAP_MODES)
@pytest.mark.parametrize("name", SAMPLERS)
def test_sampler_matches_its_oracle(prober, source, wrap, name):
    for w, h in SIZES:
        img, st, expectation = _sampler_case(name, w, h, wrap)
        mode = np.full(len(st), WRAP_MODES[wrap], np.float32)
        res = run_hook(prober, name, [st, mode], file=FILES[source], texture=img)
        assert res.implemented
        check(expectation, res.values, st, f"{source}: {name} {w}x{h} {wrap}")


@functools.lru_cache(maxsize=None)
def _sampler_case(name: str, w: int, h: int, wrap: str):
    """The texture, the inputs and the oracle's expectation, once for every source (the oracle, with its
    float32 intervals and wrong formulas, costs far more than the probe)."""
    img, st = texel_image(w, h), st_inputs(w, h)
    return img, st, getattr(oracle, f"expect_{name}")(img, st, wrap)


def test_oracle_values_at_centres_and_between():
    img = np.zeros((1, 2, 4))
    img[0, 1] = 1.0  # texel 0 black, texel 1 white
    st = np.array([[0.25, 0.5], [0.75, 0.5], [0.5, 0.5], [0.375, 0.5], [0.0, 0.5]])
    np.testing.assert_allclose(oracle.sample_bilinear(img, st, "clamp")[:, 0], [0, 1, 0.5, 0.25, 0.0])
    np.testing.assert_allclose(oracle.sample_bilinear(img, st, "repeat")[:, 0], [0, 1, 0.5, 0.25, 0.5])
    np.testing.assert_allclose(oracle.sample_hermite(img, st, "clamp")[:, 0], [0, 1, 0.5, 0.15625, 0.0])
    np.testing.assert_allclose(oracle.sample_nearest(img, st, "clamp")[:, 0], [0, 1, 1, 0, 0])
    np.testing.assert_array_equal(oracle.wrap_texel(np.array([[-1, 5]]), np.array([[4, 4]]), "repeat"), [[3, 1]])
    np.testing.assert_array_equal(oracle.wrap_texel(np.array([[-1, 5]]), np.array([[4, 4]]), "clamp"), [[0, 3]])


def test_acceptance_rejects_the_corner_convention():
    """The slides' u' measured from the texel's corner instead of its centre is half a texel off."""
    from framework.oracles.expect import accepts

    img = texel_image(8, 8)
    st = st_inputs(8, 8, boundaries=False)[:500]
    corner = oracle.sample_bilinear(img, st + 0.5 / 8, "repeat")  # = weights from u − ⌊u⌋
    assert accepts(oracle.expect_sample_bilinear(img, st, "repeat"), corner).mean() < 0.2
