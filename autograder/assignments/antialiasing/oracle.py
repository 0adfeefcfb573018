"""Float64 oracles for 06_antialiasing, from the slides ("Filtres", "Filtre idéal", "Échantillonnage adaptatif")
and the README's contracts, independently of the solutions: the four filters, the normalised resolve, the adaptive
refinement decision; plus the usual mistakes' outputs on the same inputs, which the judge matches to name one.

The samples of an image are given as arrays (the framework's store, framework/features/antialiasing/store.py,
lays the same data out for GL): `colours` (H, W, K, 3) linear RGB, `grids` (H, W, K) int, the position grid of
each sample (−1: the pixel has no sample k), `positions` (L, K, 2) in [0, 1)², grid ℓ's position of sample k.
Pixel (x, y) is column x, row y, with y up (GL's window coordinates, row 0 at the bottom).
"""

from __future__ import annotations

import numpy as np

from framework.oracles.expect import Expectation, mistake, tolerance_from_float32

FILTERS = ("box", "tent", "gaussian", "lanczos")  # antialiasing_support.glsl's FILTER_* = index here


# --- the patterns --------------------------------------------------------------------------------------------


def regular_grid(n: int) -> np.ndarray:
    """(n², 2): the n×n stratum centres, sorted by (x, y): what regular_pattern must give each pixel, in any order."""
    c = np.linspace(0.5 / n, 1 - 0.5 / n, n)
    x, y = np.meshgrid(c, c, indexing="ij")
    return np.column_stack([x.ravel(), y.ravel()])


# --- the filters -----------------------------------------------------------------------------------------


def _sinc(x: np.ndarray) -> np.ndarray:
    return np.sinc(x)  # numpy's sinc is sin(πx)/(πx), 1 at 0


def weight(dx, dy, radius, kind, sigma_of=lambda r: r / 3.0, tent_radius=lambda r: r, gauss_square=True,
           box_round=False, lanczos_window=True) -> np.ndarray:
    """The filter's weight at offset (dx, dy) pixels, support `radius`, filter index `kind` (FILTERS). The
    keyword arguments are the mistakes' knobs (a Gaussian with σ for σ², a tent of another radius…)."""
    dx, dy, r = (np.asarray(a, np.float64) for a in (dx, dy, radius))
    kind = np.clip(np.rint(np.asarray(kind, np.float64)).astype(int), 0, 3)
    d = np.hypot(dx, dy)

    def box():
        return ((d <= r) if box_round else (np.maximum(np.abs(dx), np.abs(dy)) <= r)).astype(np.float64)

    def tent():
        return np.maximum(0.0, 1.0 - d / tent_radius(r))

    def gauss():
        s = sigma_of(r)
        return np.where(d <= r, np.exp(-d * d / (2.0 * (s * s if gauss_square else s))), 0.0)

    def lanczos():
        def lobe(x):
            win = _sinc(x / r) if lanczos_window else 1.0
            return np.where(np.abs(x) < r, _sinc(x) * win, 0.0)
        return lobe(dx) * lobe(dy)

    # each filter only where it is asked for (a resolve asks for one: the grader's time is mostly here)
    shape = np.broadcast_shapes(d.shape, r.shape, kind.shape)
    out = np.zeros(shape)
    for k in np.unique(kind):
        out = np.where(kind == k, np.broadcast_to((box, tent, gauss, lanczos)[k](), shape), out)
    return out


def weight_expectation(d: np.ndarray, radius: np.ndarray, kind: np.ndarray) -> Expectation:
    """filter_weight(d, radius, kind) on rows of d (N, 2), radius (N,), kind (N,): the value, its float32
    interval (a step at the support's edge accepts either side), and the mistakes."""
    d = np.asarray(d, np.float64)
    args = [d[:, 0], d[:, 1], np.asarray(radius, np.float64), np.asarray(kind, np.float64)]
    value, low, high = tolerance_from_float32(lambda x, y, r, k: weight(x, y, r, np.rint(k)), args,
                                              rel=[1e-6, 1e-6, 1e-6, 0.0], floor=2e-6)
    exp = Expectation(value=value, low=low, high=high, components=("weight",))
    kinds = np.rint(args[3])
    only = lambda k, v: np.where(kinds == k, v, value[:, 0])  # noqa: E731 a mistake of one filter only
    mistakes = [
        mistake(exp, "the tent's radius is wrong: the weight is 1 − |d|/radius, reaching 0 at |d| = radius",
                only(1, weight(*args[:3], 1, tent_radius=lambda r: 2 * r))),
        mistake(exp, "the tent's radius is wrong: the weight is 1 − |d|/radius, reaching 0 at |d| = radius "
                     "(here it ignores radius)", only(1, weight(*args[:3], 1, tent_radius=lambda r: 1.0 + 0 * r))),
        mistake(exp, "the Gaussian divides by 2σ instead of 2σ²: exp(−|d|²/(2σ²)), σ = radius/3",
                only(2, weight(*args[:3], 2, gauss_square=False))),
        mistake(exp, "the Gaussian's σ is not radius/3 (σ = radius/3: the support is cut at 3σ)",
                only(2, weight(*args[:3], 2, sigma_of=lambda r: r))),
        mistake(exp, "the box is a square, max(|d.x|, |d.y|) ≤ radius, not the disc |d| ≤ radius",
                only(0, weight(*args[:3], 0, box_round=True))),
        mistake(exp, "Lanczos is sinc(x)·sinc(x/radius) inside |x| < radius: the window sinc(x/radius) is missing",
                only(3, weight(*args[:3], 3, lanczos_window=False))),
    ]
    return Expectation(value=value, low=low, high=high, components=("weight",), mistakes=tuple(mistakes))


def weight_classes(d: np.ndarray, radius: np.ndarray, kind: np.ndarray) -> np.ndarray:
    """A class per row: the filter, and whether d lies at its support's edge (within 1e-3 of it)."""
    d, r = np.asarray(d, np.float64), np.asarray(radius, np.float64)
    names = np.array(FILTERS)[np.clip(np.rint(np.asarray(kind, np.float64)).astype(int), 0, 3)]
    edge = np.isclose(np.hypot(d[:, 0], d[:, 1]), r, atol=1e-3) | np.isclose(np.abs(d).max(axis=1), r, atol=1e-3)
    return np.char.add(names, np.where(edge, " at the support's edge", ""))


# --- the resolve -----------------------------------------------------------------------------------------


def _gather(colours, grids, positions, pixel, reach: int):
    """(offsets (N, M, 2) from the pixel's centre, colours (N, M, 3), present (N, M)) of every sample of every
    pixel within `reach` pixels of each row's pixel."""
    colours, grids = np.asarray(colours, np.float64), np.asarray(grids)
    positions = np.asarray(positions, np.float64)
    h, w, k = grids.shape
    pixel = np.asarray(pixel).astype(int)
    offs, cols, present = [], [], []
    for oy in range(-reach, reach + 1):
        for ox in range(-reach, reach + 1):
            q = pixel + np.array([ox, oy])
            inside = (q[:, 0] >= 0) & (q[:, 0] < w) & (q[:, 1] >= 0) & (q[:, 1] < h)
            qx, qy = np.clip(q[:, 0], 0, w - 1), np.clip(q[:, 1], 0, h - 1)
            g = grids[qy, qx]  # (N, K)
            pos = positions[np.maximum(g, 0), np.arange(k)[None, :]]  # (N, K, 2)
            offs.append(q[:, None, :] + pos - (pixel[:, None, :] + 0.5))
            cols.append(colours[qy, qx])
            present.append((g >= 0) & inside[:, None])
    return np.concatenate(offs, 1), np.concatenate(cols, 1), np.concatenate(present, 1)


def resolved_pixel(colours, grids, positions, pixel, radius, kind, normalise: bool = True, clamp: bool = True,
            own_only: bool = False, by_count: bool = False) -> np.ndarray:
    """(N, 3): Σ w·c / Σ w over the samples within each row's filter support (radius, kind: (N,) or scalars),
    clamped to ≥ 0 (0 where Σ w = 0). The keywords are the mistakes' knobs."""
    pixel = np.asarray(pixel).astype(int)
    n = len(pixel)
    radius, kind = (np.broadcast_to(np.asarray(a, np.float64), (n,)) for a in (radius, kind))
    out = np.zeros((n, 3))
    for r, k in set(zip(radius.tolist(), kind.tolist())):
        rows = (radius == r) & (kind == k)
        off, col, present = _gather(colours, grids, positions, pixel[rows], 0 if own_only else int(np.floor(r + 0.5)))
        w = weight(off[..., 0], off[..., 1], r, k) * present
        total = (present.sum(1) if by_count else w.sum(1))[:, None]
        sums = (w[..., None] * col).sum(1)
        with np.errstate(invalid="ignore", divide="ignore"):
            out[rows] = np.where(total != 0, sums / total, 0.0) if normalise else sums
    return np.maximum(out, 0.0) if clamp else out


def resolve_expectation(colours, grids, positions, pixel, radius, kind, tol: float = 2e-5) -> Expectation:
    """resolve_pixel on these samples at each row's pixel (N, 2), radius and filter (N,): rgb and alpha 1,
    within tol (float32 sums of up to a few hundred weighted samples) of the colours' largest magnitude, and
    the usual mistakes."""
    value = resolved_pixel(colours, grids, positions, pixel, radius, kind)
    value = np.column_stack([value, np.ones(len(value))])
    slack = tol * max(1.0, float(np.abs(colours).max()))
    exp = Expectation(value=value, low=value - slack, high=value + slack, components=("r", "g", "b", "a"))
    one = lambda rgb: np.column_stack([rgb, np.ones(len(rgb))])  # noqa: E731
    args = (colours, grids, positions, pixel, radius, kind)
    mistakes = [
        mistake(exp, "the weights are not normalised: divide Σ w·colour by Σ w, the weights this pixel's samples "
                     "actually have", one(resolved_pixel(*args, normalise=False))),
        mistake(exp, "divided by the number of samples, not by Σ w: the weights must add up to 1",
                one(resolved_pixel(*args, by_count=True))),
        mistake(exp, "negative results are not clamped: Lanczos's negative lobes may undershoot, the output is "
                     "max(Σ w·c / Σ w, 0)", one(resolved_pixel(*args, clamp=False))),
        mistake(exp, "only the pixel's own samples are filtered: a filter wider than ½ reaches its neighbours' "
                     "samples (pixels within ⌊radius + ½⌋)", one(resolved_pixel(*args, own_only=True))),
    ]
    return Expectation(value=value, low=exp.low, high=exp.high, components=exp.components, mistakes=tuple(mistakes))


def resolve_classes(pixel, size: tuple[int, int], radius, kind) -> np.ndarray:
    """The filter, and whether its support leaves the image."""
    w, h = size
    p = np.asarray(pixel)
    reach = np.floor(np.broadcast_to(np.asarray(radius, np.float64), (len(p),)) + 0.5)
    border = (p[:, 0] < reach) | (p[:, 1] < reach) | (p[:, 0] >= w - reach) | (p[:, 1] >= h - reach)
    names = np.array(FILTERS)[np.broadcast_to(np.asarray(kind).astype(int), (len(p),))]
    return np.char.add(names, np.where(border, " at the image's border", " inside"))


# --- adaptive supersampling ---------------------------------------------------------------------------------


def extended_grid(colours, levels, pixel, level: int) -> np.ndarray:
    """(N, m + 2, m + 2, 3), [j + 1, i + 1] = grid sample (i, j) of each row's pixel at `level` (m = 2^level), its
    border rows and columns the adjacent pixels' nearest samples (their own levels from `levels` (H, W), −1: no
    sample), NaN where there is none (outside the image, the corners)."""
    colours = np.asarray(colours, np.float64)
    levels = np.asarray(levels).astype(int)
    h, w = levels.shape
    pixel = np.asarray(pixel).astype(int)
    m = 1 << level
    n = len(pixel)
    out = np.full((n, m + 2, m + 2, 3), np.nan)
    own = colours[pixel[:, 1], pixel[:, 0], : m * m].reshape(n, m, m, 3)
    out[:, 1:-1, 1:-1] = own
    r = np.arange(m)
    for dx, dy in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        q = pixel + np.array([dx, dy])
        inside = (q[:, 0] >= 0) & (q[:, 0] < w) & (q[:, 1] >= 0) & (q[:, 1] < h)
        qx, qy = np.clip(q[:, 0], 0, w - 1), np.clip(q[:, 1], 0, h - 1)
        lq = levels[qy, qx]
        ok = inside & (lq >= 0)
        mq = 1 << np.maximum(lq, 0)  # (N,)
        along = ((2 * r[None, :] + 1) * mq[:, None]) // (2 * m)  # (N, m): the nearest index along the border
        across = np.where(np.array(dx + dy) < 0, mq - 1, 0)[:, None] * np.ones((1, m), int)  # last or first
        ii, jj = (across, along) if dx else (along, across)
        vals = colours[qy[:, None], qx[:, None], jj * mq[:, None] + ii]  # (N, m, 3)
        vals = np.where(ok[:, None, None], vals, np.nan)
        if dx:
            out[:, 1:-1, 0 if dx < 0 else -1] = vals
        else:
            out[:, 0 if dy < 0 else -1, 1:-1] = vals
    return out


def _differs(colours, levels, pixel, level, threshold, axes=("x", "y")) -> np.ndarray:
    """(N,) bool: some two adjacent samples of each row's extended level grid (along `axes`) differ by more than
    its threshold."""
    pixel = np.asarray(pixel).astype(int)
    level = np.asarray(level).astype(int)
    threshold = np.broadcast_to(np.asarray(threshold, np.float64), (len(pixel),))
    out = np.zeros(len(pixel), bool)
    for lv in set(level.tolist()):
        rows = level == lv
        e = extended_grid(colours, levels, pixel[rows], lv)
        t = threshold[rows][:, None, None, None]
        hit = np.zeros(int(rows.sum()), bool)
        with np.errstate(invalid="ignore"):
            if "x" in axes:
                hit |= (np.abs(np.diff(e[:, 1:-1], axis=2)) > t).any(axis=(1, 2, 3))
            if "y" in axes:
                hit |= (np.abs(np.diff(e[:, :, 1:-1], axis=1)) > t).any(axis=(1, 2, 3))
        out[rows] = hit
    return out


def adaptive_level(colours, levels, pixel, level, threshold, max_level, axes=("x", "y"),
                   capped: bool = True, own_only: bool = False) -> np.ndarray:
    """(N,): level + 1 where the row's pixel has adjacent samples (its level grid, with the neighbouring pixels'
    nearest samples around it) that differ by more than threshold and level < max_level, else level."""
    level = np.asarray(level).astype(int)
    alone = np.full(np.shape(levels), -1) if own_only else levels  # the mistake: no neighbour has samples
    refine = _differs(colours, alone, pixel, level, threshold, axes)
    if capped:
        refine &= level < np.asarray(max_level).astype(int)
    return np.where(refine, level + 1, level).astype(np.float64)


def adaptive_expectation(colours, levels, pixel, level, threshold, max_level, margin: float = 1e-6) -> Expectation:
    """adaptive_level at each row (pixel (N, 2), level, threshold, max_level (N,)) on `colours` (H, W, K, 3) with
    each pixel's level in `levels` (H, W): the decision, either accepted where some difference lies within `margin`
    of the threshold; and the mistakes."""
    threshold = np.asarray(threshold, np.float64)
    args = (colours, levels, pixel, level)
    value = adaptive_level(*args, threshold, max_level)
    lo = np.minimum(adaptive_level(*args, threshold + margin, max_level), value)
    hi = np.maximum(adaptive_level(*args, threshold - margin, max_level), value)
    exp = Expectation(value=value[:, None], low=lo[:, None], high=hi[:, None], components=("level",))
    mistakes = [
        mistake(exp, "the maximum level is not enforced: at level = max_level the pixel is done, whatever its "
                     "samples", adaptive_level(*args, threshold, max_level, capped=False)),
        mistake(exp, "only horizontal neighbours are compared: vertical neighbours ((i, j) and (i, j + 1), the "
                     "upper and lower pixels' included) differ too",
                adaptive_level(*args, threshold, max_level, axes=("x",))),
        mistake(exp, "only vertical neighbours are compared: horizontal neighbours ((i, j) and (i + 1, j), the "
                     "left and right pixels' included) differ too",
                adaptive_level(*args, threshold, max_level, axes=("y",))),
        mistake(exp, "the neighbouring pixels' samples are not compared: an edge between the pixel's own samples "
                     "shows only against the adjacent pixels' (rows and columns −1 and m, texgl_aa_grid_sample)",
                adaptive_level(*args, threshold, max_level, own_only=True)),
    ]
    return Expectation(value=exp.value, low=exp.low, high=exp.high, components=exp.components,
                       mistakes=tuple(mistakes))


def adaptive_classes(colours, levels, pixel, level, threshold, max_level) -> np.ndarray:
    """Which neighbours differ (none, horizontal only, vertical only, both), and level = max_level apart."""
    x = _differs(colours, levels, pixel, level, threshold, ("x",))
    y = _differs(colours, levels, pixel, level, threshold, ("y",))
    names = np.array(["flat", "horizontal neighbours differ", "vertical neighbours differ", "both differ"])
    at_max = np.asarray(level) >= np.asarray(max_level)
    return np.char.add(names[x.astype(int) + 2 * y.astype(int)], np.where(at_max, ", at max_level", ""))
