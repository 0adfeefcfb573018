"""What the 06_antialiasing tests share. The filter, resolve and adaptive probes take their expectations from the
oracles (`oracles.load("antialiasing")`), on samples the tests build, with the usual mistakes named by the judge.

The sample patterns are random: the grader never compares them with the solution's stream. It checks what every
correct pattern satisfies — the shape, [0, 1)², one sample per stratum (jittered), the regular grid's centres — and
the distribution statistically, on fixed seeds, at significance ALPHA for each statistic: uniformity inside the
strata (jittered) or over the pixel (random), independence between pixels, between the samples of one pixel and
between x and y (judge_pattern lists them; each failure names the one it measured). A correct pattern fails one
statistic with probability ALPHA; the seeds are fixed, so a submission's verdict does not change from run to run.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from autograder import oracles
from autograder.expect import ProbeFailure
from framework.features.antialiasing.store import store_array

oracle = oracles.load("antialiasing")

ALPHA = 1e-4  # per statistic (the solution on 1000 seeds: see tests/antialiasing/test_statistics.py)
CELLS = 4  # χ² cells per axis


# --- statistics (pure: the student package ships no scipy) ----------------------------------------------------


def ks_uniform(x: np.ndarray) -> tuple[float, float]:
    """Kolmogorov–Smirnov against U[0, 1): (D, p), p by the asymptotic series with Stephens' correction."""
    x = np.sort(np.asarray(x, np.float64).ravel())
    n = len(x)
    i = np.arange(1, n + 1)
    d = float(max((i / n - x).max(), (x - (i - 1) / n).max()))
    lam = (math.sqrt(n) + 0.12 + 0.11 / math.sqrt(n)) * d
    p = 2.0 * sum((-1) ** (k - 1) * math.exp(-2.0 * k * k * lam * lam) for k in range(1, 101))
    return d, float(min(1.0, max(0.0, p)))


def chi2_sf(x: float, dof: int) -> float:
    """P(χ²_dof ≥ x), by the Wilson–Hilferty cube-root normal approximation (accurate to ~1e-3 for dof ≥ 10)."""
    z = ((x / dof) ** (1.0 / 3.0) - (1.0 - 2.0 / (9.0 * dof))) / math.sqrt(2.0 / (9.0 * dof))
    return 0.5 * math.erfc(z / math.sqrt(2.0))


def chi2_independence(table: np.ndarray) -> tuple[float, int, float]:
    """χ² of a contingency table (rows, cells) against independence of row and cell (each cell's expectation from
    its row's and its column's totals): (χ², dof, p). Non-uniform but independent rows pass it."""
    table = np.asarray(table, np.float64)
    expected = table.sum(1, keepdims=True) * table.sum(0, keepdims=True) / table.sum()
    keep = expected > 0
    x = float(((table - expected) ** 2 / np.where(keep, expected, 1.0))[keep].sum())
    dof = (table.shape[0] - 1) * (int((table.sum(0) > 0).sum()) - 1)
    return x, dof, chi2_sf(x, dof) if dof > 0 else 1.0


def _cell(u: np.ndarray) -> np.ndarray:
    """The CELLS × CELLS cell of points u (…, 2) in [0, 1)²."""
    c = np.clip(np.floor(u * CELLS).astype(int), 0, CELLS - 1)
    return c[..., 1] * CELLS + c[..., 0]


def _per_index_table(u: np.ndarray) -> np.ndarray:
    """(count, CELLS²): how many pixels put sample k (or stratum k's sample) in each cell."""
    cells = _cell(u)  # (pixels, count)
    return np.stack([np.bincount(cells[:, k], minlength=CELLS * CELLS) for k in range(cells.shape[1])])


# --- the patterns ---------------------------------------------------------------------------------------------


# What each check of a pattern measured (the hint follows from which one failed; the class report counts these).
SHAPE = "the pattern's shape"
RANGE = "positions in [0, 1)²"
CENTRES = "the regular grid's stratum centres"
STRATIFIED = "stratification: one sample per stratum"
SAME_PATTERN = "the same pattern in every pixel"
BETWEEN_PIXELS = "independence between pixels and of the sample's index"
WITHIN_PIXEL = "independence between the samples of one pixel"
UNIFORM = "uniformity"
X_AND_Y = "independence between x and y"
PAIR_BINS = 8  # bins per axis of the within-pixel test's (sample 2k, sample 2k + 1) table


@dataclass(frozen=True)
class PatternVerdict:
    """What judge_pattern found: the check that failed (one of the names above; '' when every check passed) and
    the message for the student."""
    test: str = ""
    message: str = ""

    def __bool__(self) -> bool:
        return bool(self.test)


def _pair_table(u: np.ndarray, axis: int) -> np.ndarray:
    """(PAIR_BINS, PAIR_BINS): over every pixel, how often sample 2k falls in bin a and sample 2k + 1 in bin b
    along `axis` (disjoint pairs: independent under the hypothesis, so the χ² holds)."""
    pairs = u.shape[1] // 2
    bins = np.clip(np.floor(u[:, : 2 * pairs, axis] * PAIR_BINS).astype(int), 0, PAIR_BINS - 1)
    first, second = bins[:, 0::2].ravel(), bins[:, 1::2].ravel()
    return np.bincount(first * PAIR_BINS + second, minlength=PAIR_BINS ** 2).reshape(PAIR_BINS, PAIR_BINS)


def judge_pattern(name: str, got, n: int, pixels: int) -> PatternVerdict:
    """A PatternVerdict naming the first check `got` fails as a `name` pattern (regular, jittered, random) of n (n²
    for the grids, n for random) samples in each of `pixels` pixels; an empty one when it passes them all.

    The checks, in this order, each at significance ALPHA where it is statistical: the shape; the range; the
    regular grid's centres; stratification (one sample per stratum, jittered); the same pattern in every pixel
    (exactly); independence between pixels and of the sample's index (χ² of the (sample index, cell) table
    across pixels: where sample k lands must not depend on k, and pixels that repeat each other's patterns
    inflate it); independence between the samples of one pixel (χ² of sample 2k's bin against
    sample 2k + 1's, along x and along y: one offset shared by every stratum of a pixel fails it, though each
    sample alone is uniform); uniformity (Kolmogorov–Smirnov along x and along y, inside the strata for
    jittered); independence between x and y (χ² of the (x bin, y bin) table of all samples). A dependence is
    tested before uniformity: a pattern whose samples repeat each other is not a sample of the uniform law, and
    the uniformity tests would blame the distribution for it."""
    count = n if name == "random" else n * n
    what = f"{name}_pattern({n}, {pixels}, seed)"
    got = np.asarray(got, np.float64)
    if got.shape != (pixels, count, 2):
        return PatternVerdict(SHAPE, f"{what}: {SHAPE} is {got.shape}, expected ({pixels}, {count}, 2): (pixels, "
                                     "samples, (x, y))")
    if not np.isfinite(got).all() or (got < 0).any() or (got >= 1).any():
        p, k, _ = np.argwhere(~np.isfinite(got) | (got < 0) | (got >= 1))[0]
        return PatternVerdict(RANGE, f"{what}: pixel {p} sample {k} is ({got[p, k, 0]:.17g}, {got[p, k, 1]:.17g}): "
                                     f"{RANGE} only, finite (1 excluded)")
    if name == "regular":
        want = oracle.regular_grid(n)  # sorted by (x, y)
        for p in range(pixels):
            have = got[p][np.lexsort((got[p][:, 1], got[p][:, 0]))]
            if np.abs(have - want).max() > 1e-9:
                return PatternVerdict(CENTRES, f"{what}: pixel {p} has ({have[0, 0]:.4g}, {have[0, 1]:.4g})…, "
                                               f"expected {CENTRES}, the {n}×{n} ((i + ½)/n, (j + ½)/n), e.g. "
                                               f"({want[0, 0]:g}, {want[0, 1]:g}) (any order)")
        return PatternVerdict()
    if name == "jittered":
        strata = np.clip(np.floor(got * n).astype(int), 0, n - 1)
        index = strata[..., 1] * n + strata[..., 0]
        for p in range(pixels):
            counts = np.bincount(index[p], minlength=n * n)
            if (counts != 1).any():
                full, empty = int(np.argmax(counts)), int(np.argmin(counts))
                return PatternVerdict(STRATIFIED, f"{what}: {STRATIFIED} fails: a sample outside its stratum: pixel "
                                      f"{p} has {counts[full]} samples in stratum ({full % n}, {full // n}) and none "
                                      f"in ({empty % n}, {empty // n}): stratum (i, j) = [i/n, (i+1)/n) × [j/n, "
                                      "(j+1)/n), jittered inside it only")
        u = got * n - strata  # the position inside the stratum, in [0, 1)²
        order = np.argsort(index, axis=1)
        u = np.take_along_axis(u, order[..., None], axis=1)  # sorted by stratum: column k is stratum k
        where, each = "inside its stratum", "stratum"
    else:
        u = got
        where, each = "over the pixel", "sample"
    if pixels > 1 and (got == got[:1]).all():
        return PatternVerdict(SAME_PATTERN, f"{what}: {SAME_PATTERN}: every pixel's samples are at the same "
                                            "positions; draw them afresh for each pixel (the rng's stream, not a "
                                            "pattern repeated), or the error turns into a regular pattern again")
    if pixels >= 5 * CELLS * CELLS and u.shape[1] > 1:
        x, dof, p = chi2_independence(_per_index_table(u))
        if p < ALPHA:
            why = ("random samples are independent of their index: no strata, no order" if name == "random" else
                   "close to the same jitter in every pixel; draw each pixel's samples afresh")
            return PatternVerdict(BETWEEN_PIXELS, f"{what}: {BETWEEN_PIXELS} fails (χ² = {x:.1f}, {dof} degrees of "
                                  f"freedom, p = {p:.2g} < {ALPHA:g}: where sample k lands depends on k across "
                                  f"pixels): {why}")
    if u.shape[1] > 1 and pixels * (u.shape[1] // 2) >= 5 * PAIR_BINS ** 2:
        for axis, label in ((0, "x"), (1, "y")):
            x, dof, p = chi2_independence(_pair_table(u, axis))
            if p < ALPHA:
                return PatternVerdict(WITHIN_PIXEL, f"{what}: {WITHIN_PIXEL} fails along {label} (χ² of {each} "
                                      f"2k's position {where} against {each} 2k + 1's, {x:.1f}, {dof} degrees of "
                                      f"freedom, p = {p:.2g} < {ALPHA:g}): each {each}'s position is drawn on its "
                                      f"own, not shared with the pixel's other {each}s")
    for axis, label in ((0, "x"), (1, "y")):
        d, p = ks_uniform(u[..., axis])
        if p < ALPHA:
            return PatternVerdict(UNIFORM, f"{what}: {UNIFORM} fails: the positions are not uniform {where} along "
                                  f"{label} (Kolmogorov–Smirnov D = {d:.3g}, p = {p:.2g} < {ALPHA:g}): each sample "
                                  f"is uniform {where}")
    cells = _cell(u).ravel()
    x, dof, p = chi2_independence(np.bincount(cells, minlength=CELLS * CELLS).reshape(CELLS, CELLS))
    if p < ALPHA:
        return PatternVerdict(X_AND_Y, f"{what}: {X_AND_Y} fails (χ² of the {CELLS}×{CELLS} (y bin, x bin) table, "
                              f"{x:.1f}, {dof} degrees of freedom, p = {p:.2g} < {ALPHA:g}): x and y are drawn "
                              "independently")
    return PatternVerdict()


def check_pattern(call, name: str, n: int, pixels: int, seed: int) -> np.ndarray:
    """The student's pattern hook on (n, pixels, seed) in the runner, judged; ProbeFailure naming the check that
    failed (what it measured)."""
    got = call("patterns.py", f"{name}_pattern", n, pixels, seed)[0]
    verdict = judge_pattern(name, got, n, pixels)
    if verdict:
        raise ProbeFailure(verdict.message, mistakes=(verdict.test,))
    return np.asarray(got)


def check_reproducible(call, name: str, n: int, seed: int) -> None:
    """The same seed gives the same pattern, another seed another one."""
    a, b, c = (np.asarray(call("patterns.py", f"{name}_pattern", n, 8, s)[0]) for s in (seed, seed, seed + 1))
    if a.shape != b.shape or not np.array_equal(a, b):
        raise ProbeFailure(f"{name}_pattern({n}, 8, {seed}) differs between two calls: make it from "
                           "np.random.default_rng(seed) alone, so a seed gives one pattern")
    if a.shape == c.shape and np.array_equal(a, c):
        raise ProbeFailure(f"{name}_pattern gives the same pattern for seeds {seed} and {seed + 1}: use the seed")


# --- the GLSL hooks -----------------------------------------------------------------------------------------------


def weight_inputs(seed: int, n: int = 1200, radii=(0.5, 0.75, 1.0, 1.5, 2.0, 2.5)) -> np.ndarray:
    """(N, 4) float32 rows (d.x, d.y, radius, filter): offsets inside and beyond the support, 0, and the support's
    edge one float32 ulp either side, along the axes and the diagonal, for every filter."""
    rng = np.random.default_rng(seed)
    r = rng.choice(radii, n)
    d = rng.uniform(-1.3, 1.3, (n, 2)) * r[:, None]
    rows = [np.column_stack([d, r])]
    for radius in radii:
        edge = np.float32(radius)
        for e in (np.nextafter(edge, np.float32(0)), edge, np.nextafter(edge, np.float32(9))):
            for direction in ((1, 0), (0, -1), (np.sqrt(0.5), np.sqrt(0.5)), (-0.6, 0.8)):
                rows.append(np.array([[e * direction[0], e * direction[1], radius]]))
        rows.append(np.array([[0.0, 0.0, radius], [0.0, 0.3 * radius, radius], [0.4 * radius, 0.0, radius]]))
    base = np.vstack(rows)
    out = np.vstack([np.column_stack([base, np.full(len(base), k)]) for k in range(4)])
    return out.astype(np.float32)


def box_ties(exp, d: np.ndarray, r: np.ndarray, k: np.ndarray):
    """The box's edge decided: max(|d.x|, |d.y|) = radius exactly (abs, max and ≤ are exact in float32) is inside,
    weight 1; the oracle's float32 interval accepts either side there, as it must for the other filters (a GPU's
    length() may round)."""
    tie = (k == 0) & (np.abs(d).max(axis=1) == r)
    if not tie.any():
        return exp
    low, high, value = exp.low.copy(), exp.high.copy(), exp.value.copy()
    low[tie], high[tie], value[tie] = 1.0, 1.0, 1.0
    return dataclasses.replace(exp, value=value, low=low, high=high)


def check_weights(probe, expect, rows: np.ndarray):
    d, r, k = rows[:, :2].astype(np.float64), rows[:, 2].astype(np.float64), rows[:, 3].astype(np.float64)
    exp = box_ties(oracle.weight_expectation(d, r, k), d, r, k)
    probed = probe("filter_weight", rows)
    return expect("filter_weight", exp, probed, {"d": d, "radius": r, "filter": k},
                  default_hint="box: max(|d.x|, |d.y|) ≤ radius; tent: max(0, 1 − |d|/radius); gaussian: "
                               "exp(−|d|²/(2σ²)), σ = radius/3, inside |d| ≤ radius; lanczos: L(d.x)·L(d.y), "
                               "L(x) = sinc(x)·sinc(x/radius) inside |x| < radius",
                  classes=oracle.weight_classes(d, r, k))


def resolve_samples(w: int, h: int, count: int, seed: int, missing: float = 0.2):
    """(colours (H, W, K, 3), grids (H, W, K), positions (1, K, 2)): jittered positions; colours in [0, 1] below, HDR
    columns between black ones above (Lanczos's negative lobes undershoot there); some pixels with fewer samples."""
    rng = np.random.default_rng(seed)
    n = int(round(math.sqrt(count)))
    i = np.arange(n)
    corner = np.stack(np.meshgrid(i, i), -1).reshape(-1, 2)
    positions = ((corner + rng.random((count, 2))) / n)[None]
    positions[0, 0] = (0.0, 0.5 / n)  # x = 0 exactly: in the pixel ⌊radius + ½⌋ to the right, on a box's edge (a tie
    # the contract decides: included), which a reach of ⌊radius⌋ misses at radius k + ½
    colours = rng.random((h, w, count, 3))
    top = slice(h // 2, h)  # above: HDR columns (up to 20) three black ones apart, where Lanczos undershoots
    colours[top, ::4] *= 20.0
    for c in (1, 2, 3):
        colours[top, c::4] = 0.0
    grids = np.zeros((h, w, count), int)
    short = rng.random((h, w)) < missing
    grids[short, count // 2:] = -1  # these pixels keep only their first half
    return colours, grids, positions


def check_resolve(probe, expect, colours, grids, positions, rows: np.ndarray):
    """resolve_pixel at rows (x, y, radius, filter) on the store of these samples, against the oracle."""
    pixel = rows[:, :2].astype(int)
    r, k = rows[:, 2].astype(np.float64), rows[:, 3].astype(np.float64)
    h, w = np.shape(grids)[:2]
    exp = oracle.resolve_expectation(colours, grids, positions, pixel, r, k)
    probed = probe("resolve_pixel", rows.astype(np.float32), texture=store_array(colours, grids, positions))
    return expect("resolve_pixel", exp, probed, {"pixel": pixel, "radius": r, "filter": k},
                  default_hint="Σ w·colour / Σ w over every sample of the pixels within ⌊radius + ½⌋, "
                               "w = filter_weight(q + position − (pixel + ½), radius, filter); 0 where Σ w = 0; "
                               "max(…, 0)",
                  classes=oracle.resolve_classes(pixel, (w, h), r, k))


def resolve_rows(w: int, h: int, combos) -> np.ndarray:
    """Every pixel of a w×h image for each (radius, filter) of `combos`: rows (x, y, radius, filter)."""
    ys, xs = np.mgrid[0:h, 0:w]
    pix = np.column_stack([xs.ravel(), ys.ravel()])
    return np.vstack([np.column_stack([pix, np.full(len(pix), r), np.full(len(pix), k)]) for r, k in combos])


def adaptive_samples(w: int, h: int, level: int, seed: int):
    """colours (H, W, 4^level, 3) of level-`level` grids on one grey with noise under the threshold 0.1: flat
    pixels, and pixels with a vertical edge (horizontal neighbours differ), a horizontal one (vertical neighbours
    differ) or both, some between the pixel's own samples only (the neighbours' samples show them)."""
    rng = np.random.default_rng(seed)
    m = 1 << level
    colours = np.full((h, w, m, m, 3), 0.4) + rng.uniform(-0.02, 0.02, (h, w, m, m, 3))
    kind = rng.choice(4, (h, w), p=[0.55, 0.15, 0.15, 0.15])
    cut = rng.integers(0, m + 1, (h, w))  # 0 or m: the edge lies on the pixel's border, between it and a neighbour
    step = rng.choice([-1, 1], (h, w, 1, 1, 1)) * rng.uniform(0.2, 0.5, (h, w, 1, 1, 1))
    jj, ii = np.mgrid[0:m, 0:m]
    right = (ii[None, None] >= cut[..., None, None])[..., None]  # a vertical edge: the right part steps
    upper = (jj[None, None] >= cut[..., None, None])[..., None]  # a horizontal edge: the upper part steps
    # the channels differ independently: half the edges step in one channel only (max(|Δr|, |Δg|, |Δb|) decides)
    one = np.eye(3)[rng.integers(0, 3, (h, w))][:, :, None, None, :]
    step = step * np.where(rng.random((h, w, 1, 1, 1)) < 0.5, one, 1.0)
    colours += np.where((kind == 1)[..., None, None, None] & right, step, 0.0)
    colours += np.where((kind == 2)[..., None, None, None] & upper, step, 0.0)
    colours += np.where((kind == 3)[..., None, None, None] & (right & upper), step, 0.0)
    return colours.reshape(h, w, m * m, 3)


def adaptive_tie_samples(w: int, h: int, level: int, seed: int):
    """colours (H, W, 4^level, 3) in values float32 holds exactly: grey ½, and edges (as adaptive_samples') that step
    by exactly ±¼ in one channel and ±⅛ in another (r, g, b chosen apart per pixel), so that at threshold ¼ every
    difference ties with it (no subdivision: "more than threshold"), at ⅛ the ¼ step subdivides and the ⅛ one ties."""
    rng = np.random.default_rng(seed)
    m = 1 << level
    kind = rng.choice(4, (h, w), p=[0.1, 0.3, 0.3, 0.3])
    cut = rng.integers(0, m + 1, (h, w))
    first = rng.integers(0, 3, (h, w))
    second = (first + rng.integers(1, 3, (h, w))) % 3
    step = (np.eye(3)[first] * 0.25 + np.eye(3)[second] * 0.125) * rng.choice([-1.0, 1.0], (h, w, 1))
    jj, ii = np.mgrid[0:m, 0:m]
    right = ii[None, None] >= cut[..., None, None]
    upper = jj[None, None] >= cut[..., None, None]
    moved = ((kind == 1)[..., None, None] & right) | ((kind == 2)[..., None, None] & upper) | \
        ((kind == 3)[..., None, None] & right & upper)
    colours = 0.5 + np.where(moved[..., None], step[:, :, None, None, :], 0.0)
    return colours.reshape(h, w, m * m, 3)


def check_adaptive(probe, expect, colours, rows: np.ndarray, margin: float = 1e-6):
    """adaptive_level at rows (x, y, level, threshold, max_level) on the store of `colours` (every pixel at the
    rows' level). Where a difference lies within `margin` of the threshold either decision is accepted; margin 0
    (exact inputs: adaptive_tie_samples) holds the hook to the contract's tie, "more than threshold"."""
    h, w, count = np.shape(colours)[:3]
    pixel, level = rows[:, :2].astype(int), rows[:, 2].astype(int)
    threshold, max_level = rows[:, 3].astype(np.float64), rows[:, 4].astype(int)
    lv = int(level[0])
    grids = np.full((h, w, count), lv)
    positions = np.zeros((lv + 1, count, 2))
    levels = np.full((h, w), lv)
    exp = oracle.adaptive_expectation(colours, levels, pixel, level, threshold, max_level, margin=margin)
    a0 = np.column_stack([pixel, level]).astype(np.float32)
    a1 = np.column_stack([threshold, max_level]).astype(np.float32)
    probed = probe("adaptive_level", a0, a1, texture=store_array(colours, grids, positions))
    return expect("adaptive_level", exp, probed,
                  {"pixel": pixel, "level": level, "threshold": threshold, "max_level": max_level},
                  default_hint="level + 1 when two horizontally or vertically adjacent samples (the neighbouring "
                               "pixels' nearest ones included) differ by more than threshold in some channel, and "
                               "level < max_level; else level",
                  classes=_tie_classes(oracle.adaptive_classes(colours, levels, pixel, level, threshold, max_level),
                                       oracle.adaptive_level(colours, levels, pixel, level, threshold - 1e-6,
                                                             max_level) != exp.value[:, 0]))


def _tie_classes(classes: np.ndarray, tied: np.ndarray) -> np.ndarray:
    """The rows where a difference equals the threshold (subdividing there is the `>=` mistake) apart."""
    return np.where(tied, np.char.add(classes, ", a difference equals threshold"), classes)


def adaptive_rows(w: int, h: int, level: int, thresholds=(0.1,), max_levels=(2, 4)) -> np.ndarray:
    ys, xs = np.mgrid[0:h, 0:w]
    pix = np.column_stack([xs.ravel(), ys.ravel()])
    return np.vstack([np.column_stack([pix, np.full(len(pix), level), np.full(len(pix), t), np.full(len(pix), m)])
                      for t in thresholds for m in max_levels])


# --- render rules ---------------------------------------------------------------------------------------------------
from autograder.compare import Rule  # noqa: E402

# A deterministic pattern (regular, adaptive's grids) on the GL_NEAREST checker: where a sample's u·n rounds to an
# integer either square is legal (GL 4.6 §8.14), and one sample of a pixel's 16 moves its colour by about 1/16 (a
# tent's largest weight is under 0.1 of the total); a wrong filter or resolve moves whole regions by more.
RENDER = Rule(failthresh=0.1, failpercent=1.0,
              reason="one of 16 samples may take the neighbouring square where its u·n rounds to an integer")
# Another correct jittered stream puts each sample elsewhere in its stratum: edge pixels then differ by the
# estimator's noise. Measured on llvmpipe at 128² (the solution with seeds 4 … 13 against the reference's seed 3):
# at most 0.98 % of the pixels over 0.15, max 0.315; a mistake of the filter or the resolve moves whole regions.
JITTERED_RENDER = Rule(failthresh=0.15, failpercent=3.0, hardfail=0.5,
                       reason="another correct jittered stream: edge pixels differ by the estimator's noise "
                              "(≤ 1 % of pixels over 0.15, max 0.32 with other seeds)")
