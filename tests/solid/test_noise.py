"""The framework's noise (noise.glsl) against its float64 oracle, and its stated properties: agreement within
float32 on a dense set of points, large coordinates included; period 256; zero at lattice points and past 2²³."""

from __future__ import annotations

import numpy as np
import pytest

from solid_files import SOLUTION  # beside this file
from autograder.assignments.solid import oracle

pytestmark = pytest.mark.gl
NOISE = "texgl_noise(texgl_arg(0).xyz)"


def noise(prober, p) -> np.ndarray:
    return prober.run(SOLUTION, NOISE, [np.asarray(p, np.float32)]).values[:, 0].astype(np.float64)


def dense_points() -> np.ndarray:
    """A 24³ grid over two cells of every octave's scale, random points to ±300 and to ±1e30 by decades."""
    g = np.linspace(-2.0, 2.0, 24)
    grid = np.stack(np.meshgrid(g, g, g), axis=-1).reshape(-1, 3)
    rng = np.random.default_rng(0)
    decades = [rng.uniform(-1, 1, (300, 3)) * 10.0 ** e for e in range(0, 31)]
    return np.concatenate([grid, rng.uniform(-300, 300, (6000, 3)), *decades]).astype(np.float32)


def test_noise_matches_the_oracle_at_the_same_float32_points(prober):
    p = dense_points()
    exp = oracle.expect_noise(p)
    got = noise(prober, p)
    worst = np.argmax(np.abs(got - exp.value[:, 0]))
    assert ((got >= exp.low[:, 0]) & (got <= exp.high[:, 0])).all(), \
        f"noise{tuple(p[worst])} = {got[worst]}, float64 {exp.value[worst, 0]}"


def test_noise_is_zero_on_the_lattice_and_past_two_to_the_23(prober):
    rng = np.random.default_rng(1)
    lattice = rng.integers(-1000, 1000, (500, 3)).astype(np.float32)
    far = (rng.uniform(1, 2, (500, 3)) * 2.0 ** rng.integers(23, 100, (500, 1))
           * rng.choice([-1, 1], (500, 3))).astype(np.float32)
    assert not np.any(noise(prober, np.concatenate([lattice, far])))


def test_noise_has_period_256_along_each_axis(prober):
    p = (np.round(np.random.default_rng(2).uniform(-8, 8, (2000, 3)) * 2**15) / 2**15).astype(np.float32)
    base = noise(prober, p)
    for axis in range(3):
        shifted = p.copy()
        shifted[:, axis] += np.float32(oracle.PERIOD)  # exact: p is a multiple of 2⁻¹⁵, the ulp at 256
        assert np.abs(noise(prober, shifted) - base).max() < 1e-5
        shifted[:, axis] -= np.float32(oracle.PERIOD / 2)  # half the period is another function
        assert np.abs(noise(prober, shifted) - base).max() > 0.3


def test_the_oracle_reads_the_glsl_table():
    assert sorted(oracle.PERM[:256].tolist()) == list(range(256))
    assert oracle.PERM[:12].tolist() == [151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53]  # Perlin's


def test_the_stated_mean_of_abs_noise_is_measured():
    """TEXGL_NOISE_ABS_MEAN, what frequency clamping puts in place of an octave, is the noise's own mean of |n|."""
    p = np.random.default_rng(3).uniform(0.0, oracle.PERIOD, (400_000, 3))
    assert abs(np.abs(oracle.noise(p)).mean() - oracle.NOISE_ABS_MEAN) < 1e-3


def test_float32_points_lose_precision_as_the_readme_states(prober):
    """The noise of a float64 point against the GLSL noise of its float32 rounding: within 2 float32 spacings
    (ulp(|p|), the gradient of the noise is below 2) up to 2²⁰, as the README's table measures."""
    rng = np.random.default_rng(4)
    for e in (0, 8, 14, 20):
        p = 2.0 ** e * (1 + rng.uniform(0, 1, (2000, 3))) * rng.choice([-1, 1], (2000, 3))
        spacing = 2.0 ** (e + 1 - 23)  # the largest ulp in [2^e, 2^(e+1)]
        assert np.abs(noise(prober, p) - oracle.noise(p)).max() <= 2 * spacing + 2e-6, e
