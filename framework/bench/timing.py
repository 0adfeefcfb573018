"""Frame times measured so that ratios hold on a noisy machine: every candidate renders in the same process, in
rounds where each renders one frame in turn (the order reversed every other round, so a slow moment hits them
all alike), after warm-up frames; the median per candidate. A frame is one render with its readback (which
waits for the GPU) and `gl.finish()`."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Hashable


def frame_times(renderer, scene, runs: int, warmup: int = 2):
    """Seconds: the first frame (a fresh renderer compiles and builds what the scene needs in it), then `warmup`
    frames untimed, then `runs` steady frames; and the first frame's Image."""
    gl = renderer.gl
    t0 = time.perf_counter()
    image = renderer.render(scene)
    gl.finish()
    first = time.perf_counter() - t0
    for _ in range(warmup):
        renderer.render(scene)
    steady = []
    for _ in range(runs):
        t0 = time.perf_counter()
        renderer.render(scene)
        gl.finish()
        steady.append(time.perf_counter() - t0)
    return first, steady, image


def interleaved(frames: dict[Hashable, Callable[[], object]], finish: Callable[[], None], runs: int,
                warmup: int = 1) -> dict[Hashable, list[float]]:
    """Seconds per frame of each callable, one a round, over `runs` interleaved rounds (index r: round r)."""
    for draw in frames.values():
        for _ in range(warmup):
            draw()
    times: dict[Hashable, list[float]] = {k: [] for k in frames}
    keys = list(frames)
    for r in range(runs):
        for k in keys if r % 2 == 0 else keys[::-1]:
            finish()
            t0 = time.perf_counter()
            frames[k]()
            finish()
            times[k].append(time.perf_counter() - t0)
    return times


def round_ratio(times: dict[Hashable, list[float]], key: Hashable, base: Hashable) -> float:
    """The median over rounds of key's time / base's time in the same round: steadier than a ratio of medians."""
    return statistics.median(t / b for t, b in zip(times[key], times[base]))


def paired(base: Callable[[], object], variants: dict[Hashable, Callable[[], object]], finish: Callable[[], None],
           runs: int, warmup: int = 1) -> tuple[float, dict[Hashable, tuple[float, float, float, float]]]:
    """The base's median seconds per frame, and per variant the median, half the interquartile range and the
    median's 95 % bootstrap interval (low, high) of variant/base over `runs` pairs, each pair two frames back to back (which first alternates): a ratio of
    neighbours is steadier on a busy machine than a ratio of medians taken across a long round."""
    for draw in (base, *variants.values()):
        for _ in range(warmup):
            draw()

    def seconds(draw: Callable[[], object]) -> float:
        finish()
        t0 = time.perf_counter()
        draw()
        finish()
        return time.perf_counter() - t0

    base_times: list[float] = []
    ratios: dict[Hashable, list[float]] = {k: [] for k in variants}
    for r in range(runs):
        for k, draw in variants.items():
            if r % 2 == 0:
                tb, tv = seconds(base), seconds(draw)
            else:
                tv, tb = seconds(draw), seconds(base)
            base_times.append(tb)
            ratios[k].append(tv / tb)
    spread = {}
    for k, values in ratios.items():
        q1, _, q3 = statistics.quantiles(values, n=4)
        spread[k] = (statistics.median(values), (q3 - q1) / 2, *bootstrap_median(values))
    return statistics.median(base_times), spread


def bootstrap_median(values: list[float], resamples: int = 2000, level: float = 0.95,
                     seed: int = 0) -> tuple[float, float]:
    """A `level` confidence interval of the median of `values` (the pairs' ratios): the percentile bootstrap,
    `resamples` resamplings of the pairs with replacement (Efron and Tibshirani 1993, ch. 13)."""
    import numpy as np

    v = np.asarray(values, np.float64)
    picks = np.random.default_rng(seed).integers(0, len(v), (resamples, len(v)))
    medians = np.median(v[picks], axis=1)
    lo, hi = np.quantile(medians, [(1 - level) / 2, (1 + level) / 2])
    return float(lo), float(hi)
