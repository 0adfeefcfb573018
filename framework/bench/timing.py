"""Frame times measured so that ratios hold on a noisy machine: every candidate renders in the same process, in
rounds where each renders one frame in turn (the order reversed every other round, so a slow moment hits them
all alike), after warm-up frames; the median per candidate. A frame is one render with its readback (which
waits for the GPU) and `gl.finish()`."""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable, Collection, Hashable
from dataclasses import dataclass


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


@dataclass(frozen=True)
class Ratio:
    """Variant/base over interleaved pairs: the median, half the interquartile range, the median's 95 % bootstrap
    interval (low, high) and the number of pairs it came from."""
    median: float
    spread: float
    low: float
    high: float
    pairs: int

    @property
    def half_width(self) -> float:
        """The interval's larger side, relative to the median (0.05: within ±5 %)."""
        return max(self.high - self.median, self.median - self.low) / self.median


def ratio(values: list[float]) -> Ratio:
    q1, _, q3 = statistics.quantiles(values, n=4)
    return Ratio(statistics.median(values), (q3 - q1) / 2, *bootstrap_median(values), len(values))


@dataclass(frozen=True)
class Stopping:
    """How many pairs: `first` for every variant, then `batch` more at a time for each variant still to settle
    whose interval is wider than ±`half_width` of its median, until none is, or it has `max_pairs`, or the call
    has run `max_seconds` (no batch starts after it; the first pairs are always taken). A variant a cap stopped
    keeps its wide interval, which the tables then say."""
    first: int
    batch: int = 0
    max_pairs: int = 0
    half_width: float = 0.05
    max_seconds: float = math.inf


def pairs_until(pair: Callable[[Hashable, int], tuple[float, float]], keys: list[Hashable],
                settle: Collection[Hashable], stop: Stopping,
                clock: Callable[[], float] = time.perf_counter) -> tuple[list[float], dict[Hashable, list[float]]]:
    """Base seconds and each key's variant/base ratios, `pair(key, index)` giving one pair's (base, variant)
    seconds; the keys in `settle` go on in batches as `stop` says (the keys of a batch interleaved, pair by pair)."""
    t0 = clock()
    base: list[float] = []
    ratios: dict[Hashable, list[float]] = {k: [] for k in keys}
    open_keys, count = list(keys), stop.first
    while open_keys:
        for _ in range(count):
            for k in open_keys:
                tb, tv = pair(k, len(ratios[k]))
                base.append(tb)
                ratios[k].append(tv / tb)
        open_keys = [k for k in open_keys if k in settle and len(ratios[k]) < stop.max_pairs
                     and ratio(ratios[k]).half_width > stop.half_width]
        if clock() - t0 >= stop.max_seconds:
            break
        count = min(stop.batch, *(stop.max_pairs - len(ratios[k]) for k in open_keys)) if open_keys else 0
        if count <= 0:
            break
    return base, ratios


def paired(base: Callable[[], object], variants: dict[Hashable, Callable[[], object]], finish: Callable[[], None],
           runs: int | Stopping, warmup: int = 1,
           settle: Collection[Hashable] = ()) -> tuple[float, dict[Hashable, Ratio]]:
    """The base's median seconds per frame, and per variant its Ratio over pairs, each pair two frames back to
    back (which first alternates): a ratio of neighbours is steadier on a busy machine than a ratio of medians
    taken across a long round. `runs` pairs each, or as many as `Stopping` says for the variants in `settle`."""
    for draw in (base, *variants.values()):
        for _ in range(warmup):
            draw()

    def seconds(draw: Callable[[], object]) -> float:
        finish()
        t0 = time.perf_counter()
        draw()
        finish()
        return time.perf_counter() - t0

    def pair(k: Hashable, index: int) -> tuple[float, float]:
        if index % 2 == 0:
            tb = seconds(base)
            return tb, seconds(variants[k])
        tv = seconds(variants[k])
        return seconds(base), tv

    stop = runs if isinstance(runs, Stopping) else Stopping(runs)
    base_times, ratios = pairs_until(pair, list(variants), settle, stop)
    return statistics.median(base_times), {k: ratio(v) for k, v in ratios.items()}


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
