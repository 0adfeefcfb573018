"""01_mapping's probe inputs: where mappings go wrong (the seam, the poles, the axis, y = ±0, a ulp either side of
where u's formula switches, texel and tile edges, the top of tile_index's exact range), and the input classes
partial credit counts (a quadrant, negatives, just below a multiple of n). float32, as the probe passes them."""

from __future__ import annotations

import numpy as np

from autograder.grids import F, JUST_BELOW_ZERO, circle, signed_zeros, sphere, square, ulp_either_side  # noqa: F401  (circle, signed_zeros, sphere, square: the tests read them here too)


def seam(radii=(1.0, 2.5)) -> np.ndarray:
    """Around the seam (+x, y ≈ 0) and the opposite side (−x): y = +0, −0, ±tiny, ±small."""
    ys = np.array([0.0, -0.0, 1e-7, -1e-7, 1e-3, -1e-3, 0.05, -0.05], dtype=F)
    pts = [[sx * r, y, z] for r in radii for sx in (1.0, -1.0) for y in ys for z in (-0.5, 0.25)]
    return np.array(pts, dtype=F)


def axis() -> np.ndarray:
    """On the z axis (r = 0): u is free, v is not."""
    return np.array([[0.0, 0.0, z] for z in (-1.0, -0.5, 0.0, 0.5, 1.0)] + [[-0.0, -0.0, 0.3]], dtype=F)


def near_poles(radii=(1.0, 3.0)) -> np.ndarray:
    """Just off the poles, where acos(z/r) loses its precision in float32."""
    eps = np.array([1e-4, 1e-3, 1e-2], dtype=np.float64)
    pts = [[e * r * c, e * r * s, sz * r * np.sqrt(1 - e * e)] for r in radii for e in eps
           for c, s in ((1, 0), (0, 1), (-0.6, -0.8)) for sz in (1.0, -1.0)]
    return np.array(pts, dtype=F)


def tiling(rng_seed: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(uv, s, n): negatives, texel boundaries (k / (s·n)), fractions of a period, large uv."""
    rng = np.random.default_rng(rng_seed)
    ns = np.array([[4, 4], [8, 2], [5, 3], [16, 16]], dtype=F)
    ss = np.array([[1, 1], [2, 3], [0.5, 1.5], [4, 4]], dtype=F)
    uv, s, n = [], [], []
    for nn, sv in zip(ns, ss):
        k = np.arange(-9, 10, dtype=np.float64)
        boundary = np.stack([(k + 0.5) / (sv[0] * nn[0]), (k + 0.25) / (sv[1] * nn[1])], 1)
        rand = rng.uniform(-3, 3, size=(40, 2))
        for block in (boundary, rand):
            uv.append(block)
            s.append(np.broadcast_to(sv, block.shape))
            n.append(np.broadcast_to(nn, block.shape))
    return (np.concatenate(uv).astype(F), np.concatenate(s).astype(F), np.concatenate(n).astype(F))


def quadrants(p: np.ndarray) -> np.ndarray:
    """(N,) class names: the quadrant of (x, y), or on an axis line (x = 0 or y = 0, zeros of either sign)."""
    x, y = p[:, 0], p[:, 1]
    names = np.where(x > 0, np.where(y > 0, "x > 0, y > 0", "x > 0, y < 0"),
                     np.where(y > 0, "x < 0, y > 0", "x < 0, y < 0"))
    return np.where((x == 0) | (y == 0), "on x = 0 or y = 0", names)


def around_seam_and_axes(radii=(1.0, 3.0), zs=(-0.5, 0.25)) -> np.ndarray:
    """One float32 ulp either side of every place where u's formula switches: y = 0 on both sides of the axis
    (the seam, x > 0; and x < 0), x = 0 (y > 0 and y < 0), and the smallest normal y."""
    tiny = np.array([0.0, np.finfo(F).tiny, -np.finfo(F).tiny], dtype=F)
    off = ulp_either_side(tiny)
    pts = []
    for r in radii:
        for z in zs:
            for d in off:
                pts += [[r, d, z], [-r, d, z], [d, r, z], [d, -r, z]]
    return np.array(pts, dtype=F)


def tile_edges(ns=((4, 4), (8, 2), (16, 16), (6, 3)), ss=((1, 1), (2, 0.5), (4, 4), (0.5, 1))):
    """(uv, s, n): u·s·n one ulp either side of every integer k in −2n … 2n (texel edges; k a multiple of n:
    tile edges; 0: the wrap point), with powers of two so that k/(s·n) is exact (and n = 6 × 3, where it is
    within an ulp, and where a modulo that is right only for powers of two shows), and just below 0; the
    other coordinate inside a texel (a third of one); then the same along v."""
    uv, s, n = [], [], []
    for nn, sv in zip(ns, ss):
        nn, sv = np.asarray(nn, np.float64), np.asarray(sv, np.float64)
        for axis in (0, 1):
            k = np.arange(-2 * nn[axis], 2 * nn[axis] + 1)
            edges = np.concatenate([ulp_either_side(k / (sv[axis] * nn[axis])), JUST_BELOW_ZERO])
            block = np.empty((edges.size, 2))
            block[:, axis] = edges
            block[:, 1 - axis] = (np.arange(edges.size) % 5 + 1 / 3) / (sv[1 - axis] * nn[1 - axis])
            uv.append(block)
            s.append(np.broadcast_to(sv, block.shape))
            n.append(np.broadcast_to(nn, block.shape))
    return np.concatenate(uv).astype(F), np.concatenate(s).astype(F), np.concatenate(n).astype(F)


def tile_top(ns=((7, 3), (1662, 1), (16, 16), (5, 6)), ss=((1, 1), (0.5, 3), (4, 0.25))):
    """(uv, s, n): |u·s·n| just below 2²⁴, the end of tile_index's exact range (README), and 2²³, both signs,
    sizes that are not powers of two among them (1662: the README's example)."""
    uv, s, n = [], [], []
    for nn in ns:
        for sv in ss:
            for sign in (1.0, -1.0):
                for k in (1, 2, 3, 10, 100, 1000, 4096):
                    x, y = sign * (2.0**24 - k - 0.5), sign * (2.0**23 - k - 0.25)
                    uv.append((x / (sv[0] * nn[0]), y / (sv[1] * nn[1])))
                    s.append(sv)
                    n.append(nn)
    return np.array(uv, F), np.array(s, F), np.array(n, F)


def tile_classes(uv, s, n) -> np.ndarray:
    """(N,) classes of tile_index inputs: negative u·s·n (either axis), within an ulp below a multiple of n,
    on other texel edges, elsewhere."""
    x = uv.astype(np.float64) * s * n
    k = np.round(x)
    near = np.abs(x - k) <= 4 * np.spacing(np.abs(x).astype(F)).astype(np.float64) + 1e-30
    below_tile = (near & (x < k) & (np.mod(k, n) == 0)).any(axis=1)
    names = np.where(near.any(axis=1), "one ulp around a texel edge", "inside texels")
    names = np.where(below_tile, "just below a multiple of n", names)
    return np.where((x < 0).any(axis=1), np.char.add("negative, ", names), names)


def probe_sets() -> dict[str, tuple[list[np.ndarray], np.ndarray | None]]:
    """hook → (args, texture): what `texgl references` records of the solution (probes.npz)."""
    points = [np.concatenate([circle(), seam(), axis()])]
    return {"cylinder_uv": (points, None), "cylinder_uv_atan": (points, None),
            "sphere_uv": ([np.concatenate([sphere(), near_poles()])], None), "planar_uv": ([square()], None),
            "tile_index": (list(tiling()), None)}
