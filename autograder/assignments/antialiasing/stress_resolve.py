"""06_antialiasing's resolve_pixel and adaptive_level under `texgl stress`, on sample stores built here
(framework/features/antialiasing/store.py's layout) against autograder/assignments/antialiasing/oracle.py.

resolve_pixel: one sample a pixel; HDR and negative colours (±1e4); samples one float32 ulp either side of each
filter's support edge (every pixel's sample at one position, so some pixel's lies at offset radius ± 1 ulp; only
the range is promised: float32's q + p − (pixel + ½) picks the side, the box's weight steps by 1 there, and a
pixel whose only sample in reach has a weight of ~1e-7 is black where that weight rounds to 0); and Lanczos weights
summing to about 0 (the own sample missing, the left and right neighbours' at offsets ∓1 ± ulps, where sinc's zeros
make both weights ~1e-8 of opposite signs: Σ w·c / Σ w is ill-conditioned, range only). Error in units of
max(1, max|colour|).
adaptive_level: equal colours, one colour channel differing by the threshold's float32 value one ulp either side
(the difference exact in float32, so the decision is exact), NaN and ±Inf colours (only the range is promised:
level or level + 1), level = max_level."""

from __future__ import annotations

import numpy as np

from framework.features.antialiasing.store import store_array
from autograder.assignments.antialiasing import oracle
from autograder.assignments.antialiasing.oracle import FILTERS
from framework.stress.inputs import ulps
from framework.stress.model import Group

F32 = np.float32
RADII = (0.5, 1.0, 1.5, 2.0)
W, H = 7, 9


def _edge_positions(radius: float) -> np.ndarray:
    """(3,) float32 x positions in [0, 1) putting a sample at offset `radius` (x = frac(radius + ½)) and one ulp
    of x either side (at 0: the smallest normal above; below 0, the previous pixel's last float32 below 1)."""
    x = ulps(np.array([(radius + 0.5) % 1.0]))
    return np.where(x < 0, np.nextafter(F32(1), F32(0)), x).astype(F32)


def _every_pixel(w: int, h: int, radius: float, kinds=range(len(FILTERS))) -> np.ndarray:
    ys, xs = np.mgrid[0:h, 0:w]
    pix = np.column_stack([xs.ravel(), ys.ravel()])
    return np.vstack([np.column_stack([pix, np.full(len(pix), radius), np.full(len(pix), k)]) for k in kinds])


def _resolve_group(label: str, colours, grids, positions, rows: np.ndarray, exact: bool = True) -> Group:
    rows = rows.astype(F32)
    pixel, r, k = rows[:, :2].astype(int), rows[:, 2].astype(np.float64), rows[:, 3].astype(np.float64)
    colours = np.asarray(colours, F32)
    rgb = oracle.resolved_pixel(colours.astype(np.float64), grids, np.asarray(positions, F32).astype(np.float64),
                          pixel, r, k)
    ref = np.column_stack([rgb, np.ones(len(rgb))])
    big = np.full(ref.shape, np.inf)
    low = np.zeros(ref.shape)
    return Group("resolve_pixel", label, [rows], rows.astype(np.float64), ref, low, big,
                 unit=max(1.0, float(np.abs(colours).max())), texture=store_array(colours, grids, positions),
                 exact=exact)


def resolve_cases() -> list[Group]:
    rng = np.random.default_rng(61)
    out = []
    one = rng.uniform(0.0, 1.0, (H, W, 1, 3))
    for r in RADII:
        out.append(_resolve_group(f"one sample a pixel, radius {r}", one, np.zeros((H, W, 1), int),
                                  rng.random((1, 1, 2)), _every_pixel(W, H, r)))
    hdr = rng.uniform(-1e4, 1e4, (H, W, 16, 3))
    i = np.arange(4)
    corner = np.stack(np.meshgrid(i, i), -1).reshape(-1, 2)
    jittered = ((corner + rng.random((16, 2))) / 4)[None]
    out.append(_resolve_group("HDR and negative colours (±1e4), 16 jittered samples, radii ½ … 2",
                              hdr, np.zeros((H, W, 16), int), jittered,
                              np.vstack([_every_pixel(W, H, r) for r in RADII])))
    edge = rng.choice([-1e30, 1e30], (H, W, 16, 3)) * rng.uniform(0.5, 1.0, (H, W, 16, 3))
    out.append(_resolve_group("colours ±1e30 (the contract's edge), 16 jittered samples, radii ½ … 4", edge,
                              np.zeros((H, W, 16), int), jittered,
                              np.vstack([_every_pixel(W, H, r) for r in (*RADII, 4.0)])))
    for r in RADII:  # a sample at offset q + px − (x + ½) = radius, px = frac(r + ½), and px one ulp either side
        positions = np.stack([_edge_positions(r), np.full(3, 0.5, F32)], axis=1)[:, None, :]
        grids = np.broadcast_to((np.arange(H) % 3)[:, None, None], (H, W, 1)).copy()  # row y: grid y mod 3
        out.append(_resolve_group(f"samples at the support's edge ± 1 ulp, radius {r}", one, grids, positions,
                                  _every_pixel(W, H, r), exact=False))
    # Σ w ≈ 0: own sample missing (checkerboard of missing pixels), the neighbours' at x offsets ∓1 ± ulps
    positions = np.stack([ulps(np.array([0.5])), np.full(3, 0.5, F32)], axis=1)[:, None, :]
    grids = np.broadcast_to((np.arange(H) % 3)[:, None, None], (H, W, 1)).copy()
    ys, xs = np.mgrid[0:H, 0:W]
    grids[(xs + ys) % 2 == 0] = -1
    lanczos = FILTERS.index("lanczos")
    out.append(_resolve_group("Lanczos, Σ w ≈ 0 (samples at sinc's zeros ± 1 ulp), radii ½ … 2", one * 4.0,
                              grids, positions, np.vstack([_every_pixel(W, H, r, [lanczos]) for r in RADII]), exact=False))
    return out


def resolve_dense_cases() -> list[Group]:
    """`texgl stress` (not --quick): one sample a pixel at 40 random positions (each the same in every pixel),
    radii ½ … 4, every filter."""
    rng = np.random.default_rng(64)
    one = rng.uniform(0.0, 1.0, (H, W, 1, 3))
    rows = np.vstack([_every_pixel(W, H, r) for r in (*RADII, 2.5, 3.0, 4.0)])
    return [_resolve_group(f"one sample a pixel, position {k + 1} of 40, radii ½ … 4", one, np.zeros((H, W, 1), int),
                           rng.random((1, 1, 2)), rows) for k in range(40)]


def _adaptive_group(label: str, colours: np.ndarray, level: int, threshold: np.ndarray, max_level: int,
                    exact: bool = True) -> Group:
    h, w, count = colours.shape[:3]
    colours = colours.astype(F32)
    ys, xs = np.mgrid[0:h, 0:w]
    pix = np.tile(np.column_stack([xs.ravel(), ys.ravel()]), (len(threshold), 1))
    t = np.repeat(np.asarray(threshold, F32), h * w)
    lv = np.full(len(pix), level)
    top = np.full(len(pix), max_level)
    ref = oracle.adaptive_level(colours.astype(np.float64), np.full((h, w), level), pix, lv, t.astype(np.float64),
                                top)[:, None]
    a0 = np.column_stack([pix, lv]).astype(F32)
    a1 = np.column_stack([t, top]).astype(F32)
    store = store_array(colours, np.full((h, w, count), level), np.zeros((level + 1, count, 2)))
    high = np.full((len(pix), 1), float(min(level + 1, max_level)))
    return Group("adaptive_level", label, [a0, a1], np.column_stack([a0, a1]).astype(np.float64), ref,
                 np.full((len(pix), 1), float(level)), high, texture=store, exact=exact)


def adaptive_cases() -> list[Group]:
    rng = np.random.default_rng(62)
    out = []
    for level in (1, 2):
        count = 4**level
        flat = np.full((6, 5, count, 3), 0.25)
        out.append(_adaptive_group(f"level {level}: equal colours, thresholds 0 and 0.1", flat, level,
                                   np.array([0.0, 0.1]), level + 1))
        # one random sample per pixel a channel brighter by d = fl32(0.25 + 0.1) − 0.25 (exact in float32)
        d = float(F32(F32(0.25) + F32(0.1)) - F32(0.25))
        step = flat.copy()
        hit = rng.integers(0, count, (6, 5))
        ys, xs = np.mgrid[0:6, 0:5]
        step[ys, xs, hit, rng.integers(0, 3, (6, 5))] += d
        out.append(_adaptive_group(f"level {level}: a difference at the threshold ± 1 ulp", step, level,
                                   ulps(np.array([d])), level + 1))
        special = flat.copy()
        special[ys, xs, hit] = rng.choice([np.nan, np.inf, -np.inf], (6, 5))[..., None]
        out.append(_adaptive_group(f"level {level}: NaN and ±Inf colours (range only)", special, level,
                                   np.array([0.1]), level + 1, exact=False))
        out.append(_adaptive_group(f"level {level} = max_level, random colours 0 … 1",
                                   rng.uniform(0.0, 1.0, flat.shape), level, np.array([0.1]), level))
    return out
