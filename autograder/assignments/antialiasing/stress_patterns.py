"""06_antialiasing's sample patterns under `texgl stress`: n (or count) = 1 … 16, one pixel to 2¹⁶ pixels, seeds 0
and 2³¹−1. Every position must be in [0, 1)²; regular_pattern's against autograder/assignments/antialiasing/oracle.py's grid
(any order: both sorted); jittered_pattern's one per stratum (each pixel's samples sorted by stratum and each
checked inside its own: two in one stratum put another out of range). The random patterns promise no value, only
the range (exact=False); their error is the distance to the stratum's (the pixel's) centre, in strata."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from autograder.assignments.antialiasing.oracle import regular_grid
from framework.stress.model import Group

SEEDS = (0, 2**31 - 1)
BELOW_ONE = float(np.nextafter(1.0, 0.0))
SIZES = {"n (random: count) = 1 … 16, 1 and 3 pixels": [(n, p) for n in range(1, 17) for p in (1, 3)],
         "many pixels (65536 at n = 1, 4096 at n = 4, 256 at n = 16)": [(1, 65536), (4, 4096), (16, 256)]}


def _called(call: Callable, hook: str, n: int, count: int, pixels: int, seed: int) -> np.ndarray:
    got = np.asarray(call(hook, n, pixels, seed), np.float64)
    if got.shape != (pixels, count, 2):
        raise ValueError(f"{hook}({n}, {pixels}, {seed}) returned shape {got.shape}, not {(pixels, count, 2)}")
    return got


def _by_stratum(p: np.ndarray, n: int) -> np.ndarray:
    """Each pixel's samples sorted by the stratum they fall in (row-major), positions outside [0, 1) last."""
    cell = np.clip(np.floor(p * n), 0, n - 1)
    key = np.where(((p >= 0) & (p < 1)).all(axis=-1), cell[..., 1] * n + cell[..., 0], n * n)
    return np.take_along_axis(p, np.argsort(key, axis=1, kind="stable")[..., None], axis=1)


def _strata(n: int) -> tuple[np.ndarray, np.ndarray]:
    """(n², 2) each stratum's lower corner and its last float64 below the upper one, row-major (y, then x)."""
    j, i = np.divmod(np.arange(n * n), n)
    corner = np.column_stack([i, j]) / n
    return corner, np.nextafter((np.column_stack([i, j]) + 1) / n, 0.0)


def _group(hook: str, label: str, sizes: list[tuple[int, int]], seed: int) -> Group:
    count = (lambda n: n) if hook == "random_pattern" else (lambda n: n * n)
    ref, low, high, shown, unit = [], [], [], [], []
    for n, pixels in sizes:
        rows = pixels * count(n)
        if hook == "jittered_pattern":
            corner, top = _strata(n)
            lo, hi, u = np.tile(corner, (pixels, 1)), np.tile(top, (pixels, 1)), 1.0 / n
        else:
            lo, hi, u = np.zeros((rows, 2)), np.full((rows, 2), BELOW_ONE), 1.0
        centre = np.tile(regular_grid(n), (pixels, 1)) if hook == "regular_pattern" else (lo + hi) / 2
        ref.append(centre)
        low.append(lo)
        high.append(hi)
        unit.append(np.full((rows, 1), u))
        shown.append(np.column_stack([np.full(rows, n), np.full(rows, pixels), np.full(rows, seed)]))

    def compute(call):
        out = []
        for n, pixels in sizes:
            p = _called(call, hook, n, count(n), pixels, seed)
            if hook == "regular_pattern":  # any order: sorted by (x, y) as the oracle's grid
                p = np.take_along_axis(p, np.lexsort((p[..., 1], p[..., 0]), axis=1)[..., None], axis=1)
            elif hook == "jittered_pattern":
                p = _by_stratum(p, n)
            out.append(p.reshape(-1, 2))
        return np.concatenate(out)

    return Group(hook, f"{label}, seed {seed}", [], np.concatenate(shown).astype(np.float64), np.concatenate(ref),
                 np.concatenate(low), np.concatenate(high), unit=np.concatenate(unit),
                 exact=hook == "regular_pattern", compute=compute)


def pattern_cases(hook: str) -> list[Group]:
    return [_group(hook, label, sizes, seed) for label, sizes in SIZES.items() for seed in SEEDS]
