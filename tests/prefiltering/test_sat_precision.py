"""Summed-area table precision: the max error of small box averages against float64, for 256² to 4096², on four
images (noise; a horizontal and a diagonal ramp, whose local mean drifts; a bright HDR quadrant of 50 at the
origin), for three tables: the naive float32 table (exact sums, stored in float32), the mean-subtracted float32
table (the previous method: fine on noise, not on ramps) and the solution's exact 64-bit integer table.

The lookups are done as the device does them: four float32 texels and float32 arithmetic for the float tables,
64-bit modular integer arithmetic then texgl_int64_to_float's conversion for the integer table
(oracle.sat_lookup); the real device checks that emulation at 4096² (the ramp and the bright quadrant). The
solution must stay under 1/255 at every size on every image; it stays within float32's own rounding of the
average (a few 10⁻⁸ on [0, 1], a few 10⁻⁶ where values reach 50).

One channel per image (the builders handle any channel count): 4096² costs 64 MB an image, not 256.
"""

from __future__ import annotations

import gc

import numpy as np
import pytest

from framework.hookspec import HOOKS
from autograder.assignments.prefiltering import oracle

SIZES = (256, 512, 1024, 2048, 4096)


def noise(n: int, seed: int = 0) -> np.ndarray:
    """Uniform in [0, 1]: the deviations from the mean cancel, the mean-subtraction method's good case."""
    return np.random.default_rng(seed).random((n, n, 1), dtype=np.float32)


def ramp(n: int) -> np.ndarray:
    """A horizontal ramp 0 → 1: its mean drifts across the image, the mean-subtraction method's weak case."""
    x = (np.arange(n, dtype=np.float32) + 0.5) / n
    return np.ascontiguousarray(np.broadcast_to(x[None, :, None], (n, n, 1)))


def diagonal(n: int) -> np.ndarray:
    """A diagonal ramp 0 → 1 along x + y."""
    x = (np.arange(n, dtype=np.float32) + 0.5) / n
    return ((x[None, :] + x[:, None]) / 2)[..., None]


def bright_corner(n: int) -> np.ndarray:
    """Noise in [0, 1] with an HDR quadrant of 50 at the origin: every far sum holds it."""
    img = noise(n, 5)
    img[: n // 2, : n // 2] = 50.0
    return img


IMAGES = {"noise": noise, "horizontal ramp": ramp, "diagonal ramp": diagonal, "bright corner (50)": bright_corner}


def boxes(n: int, count: int = 2000, seed: int = 1):
    """Small boxes (1 to 8 texels a side: the hardest case), half of them in the quarter farthest from the origin."""
    rng = np.random.default_rng(seed)
    size = rng.integers(1, 9, (count, 2))
    lo = rng.integers(0, n - 8, (count, 2))
    far = rng.random(count) < 0.5
    lo[far] = rng.integers(n // 2, n - 8, (int(far.sum()), 2))
    return lo, lo + size


def float_table(img: np.ndarray, offset: float) -> np.ndarray:
    """Σ (image − offset) over x' < x, y' < y, accumulated in float64, stored in float32."""
    s = np.zeros((img.shape[0] + 1, img.shape[1] + 1), np.float64)
    s[1:, 1:] = img[..., 0]
    s[1:, 1:] -= offset
    np.cumsum(s, axis=0, out=s)
    np.cumsum(s, axis=1, out=s)
    return s.astype(np.float32)[..., None]


def exact_averages(img: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    ch = img[..., 0]
    return np.array([ch[a[1]:b[1], a[0]:b[0]].mean(dtype=np.float64) for a, b in zip(lo, hi)])


def errors(solution, n: int, make) -> tuple[float, float, float]:
    """Max |box average − exact| for the naive, the mean-subtracted and the solution's table."""
    img = make(n)
    lo, hi = boxes(n)
    exact = exact_averages(img, lo, hi)
    out = []
    for offset in (0.0, float(img.mean(dtype=np.float64))):
        table = float_table(img, offset)
        out.append(np.abs(oracle.float_sat_lookup(table, [offset], lo, hi)[:, 0] - exact).max())
        del table
    table, scale = solution.build_sat(img)
    assert table.dtype == np.uint64 and table.shape == (n + 1, n + 1, 1)
    out.append(np.abs(oracle.sat_lookup(table, scale, lo, hi)[:, 0] - exact).max())
    del table, img
    gc.collect()
    return tuple(float(e) for e in out)


def test_sat_precision_table(solution, capsys):
    rows = {(name, n): errors(solution, n, make) for name, make in IMAGES.items() for n in SIZES}
    with capsys.disabled():
        print("\n\n  | image | size | naive float32 | mean subtracted, float32 | solution: 64-bit integer |")
        print("  |---|---|---|---|---|")
        for (name, n), (a, b, c) in rows.items():
            print(f"  | {name} | {n}² | {a:.3g} ({a * 255:.2f}/255) | {b:.3g} ({b * 255:.3f}/255) | {c:.2g} |")
    for name in IMAGES:
        stable = [rows[name, n][2] for n in SIZES]
        assert max(stable) < 1 / 255, name
        assert rows[name, 4096][0] > 1 / 255, name  # the failure the method is there for
        assert all(rows[name, n][2] <= rows[name, n][0] for n in SIZES), name
        # float32's own rounding of the result (a few ulps of the largest value), not a table's
        bound = 1e-6 if name != "bright corner (50)" else 5e-5
        assert max(stable) < bound, (name, stable)
    assert rows["horizontal ramp", 4096][1] > 1 / 255  # the previous method's failure, for the record


@pytest.mark.gl
@pytest.mark.parametrize("name", ["horizontal ramp", "bright corner (50)"])
def test_device_lookups_are_what_the_table_test_assumes(prober, glsl, solution, name):
    """The real sat_box on the GL device at 4096² gives the emulation's numbers (to a few ulps)."""
    n = 4096
    img = IMAGES[name](n)
    lo, hi = boxes(n, 2000, 4)
    table, scale = solution.build_sat(img)
    exact = exact_averages(img, lo, hi)
    emulated = oracle.sat_lookup(table, scale, lo, hi)[:, 0]
    table4 = np.broadcast_to(table, (n + 1, n + 1, 4))  # the device's table is RGBA
    del table
    args = [np.hstack([lo, hi]).astype(np.float32), np.tile(np.repeat(scale, 4), (len(lo), 1))]
    got = prober.run(glsl, HOOKS["sat_box"].call, args, texture=table4).values
    del table4
    gc.collect()
    ulp = np.spacing(np.abs(exact).astype(np.float32)).astype(np.float64)
    assert np.abs(got[:, 0] - emulated).max() <= 4 * ulp.max()
    assert np.allclose(got, got[:, :1])
    assert np.abs(got[:, 0] - exact).max() < 1e-6 * max(1.0, float(np.abs(exact).max()))
