"""Summed-area table precision: the max error of small box averages against float64, for 256² to 4096², with the
naive float32 table (exact sums, stored in float32) and with the solution's method (the mean subtracted before
summing in float64). The lookups are done as the device does them: four float32 texels, float32 arithmetic
(checked against the real device at 1024²). The solution must stay under 1/255 at 4096² on noise; on a ramp, whose
mean drifts across the image, the deviations do not cancel and the method degrades (reported, not asserted)."""

from __future__ import annotations

import gc

import numpy as np
import pytest

from framework.hookspec import HOOKS
from framework.oracles import prefiltering as oracle

SIZES = (256, 512, 1024, 2048, 4096)


def noise(n: int, seed: int = 0) -> np.ndarray:
    """(n, n, 4) uniform in [0, 1], the four channels one array (a broadcast view: 4096² costs 64 MB, not 256)."""
    one = np.random.default_rng(seed).random((n, n), dtype=np.float32)
    return np.broadcast_to(one[..., None], (n, n, 4))


def boxes(n: int, count: int = 3000, seed: int = 1):
    """Small boxes (1 to 8 texels a side: the hardest case), half of them in the quarter farthest from the origin."""
    rng = np.random.default_rng(seed)
    size = rng.integers(1, 9, (count, 2))
    lo = rng.integers(0, n - 8, (count, 2))
    far = rng.random(count) < 0.5
    lo[far] = rng.integers(n // 2, n - 8, (int(far.sum()), 2))
    return lo, lo + size


def naive_table(img: np.ndarray) -> np.ndarray:
    """Σ image over x' < x, y' < y, exact (float64), stored in float32: one channel (all four are equal here)."""
    s = np.zeros((img.shape[0] + 1, img.shape[1] + 1), np.float64)
    s[1:, 1:] = img[..., 0]
    np.cumsum(s, axis=0, out=s)
    np.cumsum(s, axis=1, out=s)
    return s.astype(np.float32)


def exact_averages(img: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    ch = img[..., 0]
    return np.array([ch[a[1]:b[1], a[0]:b[0]].mean(dtype=np.float64) for a, b in zip(lo, hi)])


def gradient(n: int) -> np.ndarray:
    """A horizontal ramp 0 → 1: its mean drifts across the image, the mean-subtraction method's weak case."""
    x = (np.arange(n, dtype=np.float32) + 0.5) / n
    return np.broadcast_to(x[None, :, None], (n, n, 4))


def errors(solution, n: int, make=noise) -> tuple[float, float]:
    img = make(n)
    lo, hi = boxes(n)
    exact = exact_averages(img, lo, hi)
    naive = naive_table(img)
    e_naive = np.abs(oracle.sat_lookup(naive[..., None], np.zeros(1), lo, hi)[:, 0] - exact).max()
    del naive
    table, offset = solution.build_sat(img)
    e_stable = np.abs(oracle.sat_lookup(table[..., :1], offset[:1], lo, hi)[:, 0] - exact).max()
    del table, img
    gc.collect()
    return float(e_naive), float(e_stable)


def test_sat_precision_table(solution, capsys):
    rows = [(n, *errors(solution, n)) for n in SIZES]
    with capsys.disabled():
        print("\n\n  | size | naive float32 SAT: max error | solution (mean subtracted): max error |")
        print("  |---|---|---|")
        for n, a, b in rows:
            print(f"  | {n}² | {a:.3g} ({a * 255:.2f}/255) | {b:.3g} ({b * 255:.4f}/255) |")
        for n in (1024, 4096):  # reported, not asserted: the method's limit
            a, b = errors(solution, n, gradient)
            print(f"  | {n}², horizontal ramp | {a:.3g} ({a * 255:.2f}/255) | {b:.3g} ({b * 255:.2f}/255) |")
    naive = dict((n, a) for n, a, _ in rows)
    stable = dict((n, b) for n, _, b in rows)
    assert stable[4096] < 1 / 255
    assert naive[4096] > 1 / 255  # the failure the method is there for
    assert all(stable[n] < naive[n] for n in SIZES)


@pytest.mark.gl
def test_device_lookups_are_what_the_table_test_assumes(prober, glsl, solution):
    """The real sat_box on the GL device at 1024² gives the float32 emulation's numbers (to a few ulps)."""
    n = 1024
    img = np.ascontiguousarray(noise(n, 3))
    lo, hi = boxes(n, 2000, 4)
    table, offset = solution.build_sat(img)
    got = prober.run(glsl, HOOKS["sat_box"].call, [np.hstack([lo, hi]).astype(np.float32)], texture=table)
    emulated = oracle.sat_lookup(table, np.zeros(4), lo, hi)
    exact = exact_averages(img, lo, hi) - offset[0]
    assert np.abs(got.values[:, 0] - exact).max() <= 2 * np.abs(emulated[:, 0] - exact).max() + 1e-6
