"""Probe inputs: grids that reach the places where mappings and samplers go wrong (seam, poles, axis,
y = ±0, negatives, large coordinates, texel boundaries). float32, as the probe passes them."""

from __future__ import annotations

import itertools

import numpy as np

F = np.float32


def circle(n: int = 64, radii=(1.0,), zs=(-1.0, -0.3, 0.0, 0.7, 1.0)) -> np.ndarray:
    """Points around the z axis: n angles (including the four axes exactly), each radius and height."""
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    pts = []
    for r in radii:
        for z in zs:
            pts.append(np.stack([r * np.cos(a), r * np.sin(a), np.full_like(a, z)], axis=1))
    p = np.concatenate(pts).astype(F)
    p[np.abs(p) < 1e-6] = 0.0  # the axes exactly
    return p


def seam(radii=(1.0, 2.5)) -> np.ndarray:
    """Around the seam (+x, y ≈ 0) and the opposite side (−x): y = +0, −0, ±tiny, ±small."""
    ys = np.array([0.0, -0.0, 1e-7, -1e-7, 1e-3, -1e-3, 0.05, -0.05], dtype=F)
    pts = [[sx * r, y, z] for r in radii for sx in (1.0, -1.0) for y in ys for z in (-0.5, 0.25)]
    return np.array(pts, dtype=F)


def axis() -> np.ndarray:
    """On the z axis (r = 0): u is free, v is not."""
    return np.array([[0.0, 0.0, z] for z in (-1.0, -0.5, 0.0, 0.5, 1.0)] + [[-0.0, -0.0, 0.3]], dtype=F)


def sphere(n: int = 48, rings: int = 13, radii=(1.0,)) -> np.ndarray:
    """Points on spheres: rings of latitude from pole to pole (both poles exactly), n longitudes."""
    th = np.linspace(0.0, np.pi, rings)
    ph = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    T, P = np.meshgrid(th, ph, indexing="ij")
    pts = []
    for r in radii:
        pts.append(np.stack([r * np.sin(T) * np.cos(P), r * np.sin(T) * np.sin(P), r * np.cos(T)], -1).reshape(-1, 3))
    p = np.concatenate(pts).astype(F)
    p[np.abs(p) < 1e-6] = 0.0
    return p


def near_poles(radii=(1.0, 3.0)) -> np.ndarray:
    """Just off the poles, where acos(z/r) loses its precision in float32."""
    eps = np.array([1e-4, 1e-3, 1e-2], dtype=np.float64)
    pts = [[e * r * c, e * r * s, sz * r * np.sqrt(1 - e * e)] for r in radii for e in eps
           for c, s in ((1, 0), (0, 1), (-0.6, -0.8)) for sz in (1.0, -1.0)]
    return np.array(pts, dtype=F)


def square(n: int = 9, extent: float = 1.0) -> np.ndarray:
    g = np.linspace(-extent, extent, n)
    X, Y = np.meshgrid(g, g)
    return np.stack([X.ravel(), Y.ravel(), np.linspace(-1, 1, X.size)], 1).astype(F)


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


def wrap_indices() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): indices −2n … 2n for sizes 1, 3, 4, 7, both modes."""
    i, n, m = [], [], []
    for size in (1, 3, 4, 7):
        k = np.arange(-2 * size - 1, 2 * size + 2)
        for mode in (0, 1):
            i.append(np.stack([k, k[::-1]], 1))
            n.append(np.tile([size, size + 1], (len(k), 1)))
            m.append(np.full(len(k), mode))
    return (np.concatenate(i).astype(F), np.concatenate(n).astype(F), np.concatenate(m).astype(F))


def texture(w: int = 5, h: int = 4, seed: int = 7) -> np.ndarray:
    """A small float texture (GL layout: row 0 is t = 0) with distinct texels, alpha 1."""
    rng = np.random.default_rng(seed)
    img = rng.uniform(0, 1, size=(h, w, 4)).astype(F)
    img[..., 3] = 1.0
    return img


def sample_points(w: int = 5, h: int = 4, extent: float = 1.0, seed: int = 3) -> np.ndarray:
    """st on texel centres, texel edges, thirds of texels, outside [0, 1] (negatives too) and random."""
    rng = np.random.default_rng(seed)
    fr = np.array([0.0, 1 / 3, 0.5, 0.75])
    u = np.concatenate([(np.arange(-w - 1, 2 * w + 1) + f) / w for f in fr])
    v = np.concatenate([(np.arange(-h - 1, 2 * h + 1) + f) / h for f in fr])
    rows = [np.stack([u, np.resize(v, u.size)], 1), np.stack([np.resize(u[::-1], v.size), v], 1),
            rng.uniform(-extent, 1 + extent, size=(64, 2))]
    return np.concatenate(rows).astype(F)


# --- input classes (01, 02): each probe row gets a class name; partial credit counts the classes without a
# wrong row, so a hook wrong on a whole class (a quadrant, negatives, one wrap mode) loses at least half.

def quadrants(p: np.ndarray) -> np.ndarray:
    """(N,) class names: the quadrant of (x, y), or on an axis line (x = 0 or y = 0, zeros of either sign)."""
    x, y = p[:, 0], p[:, 1]
    names = np.where(x > 0, np.where(y > 0, "x > 0, y > 0", "x > 0, y < 0"),
                     np.where(y > 0, "x < 0, y > 0", "x < 0, y < 0"))
    return np.where((x == 0) | (y == 0), "on x = 0 or y = 0", names)


def signed_zeros(nonzero=(-0.6, 1.3)) -> np.ndarray:
    """Points with every non-empty set of axes at +0 or −0, the other axes at each of `nonzero`: every sign of
    zero on every axis, in every combination with nonzero others."""
    pts = []
    for zeroed in itertools.product((False, True), repeat=3):
        if not any(zeroed):
            continue
        choices = [(0.0, -0.0) if z else nonzero for z in zeroed]
        pts.extend(itertools.product(*choices))
    return np.array(pts, dtype=F)


# Just below 0 by more than a denormal (a GPU flushes those to −0): where REPEAT's mod(x, n) and fract(x) round
# up to n and 1 in float32.
JUST_BELOW_ZERO = np.array([-np.finfo(F).tiny, -1e-30, -1e-9, -2.0**-24], dtype=F)


def ulp_either_side(x) -> np.ndarray:
    """float32 x and its neighbours one ulp below and above, (3·len(x),)."""
    x = np.asarray(x, dtype=F)
    return np.concatenate([np.nextafter(x, F(-np.inf)), x, np.nextafter(x, F(np.inf))])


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


def _wrap_blocks(sizes, step: int, indices) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): for each size, n = (size, size + step), indices(n along the axis) along one axis, the other
    inside, for both axes and modes."""
    i, n, m = [], [], []
    for size in sizes:
        nn = np.array([size, size + step])
        for axis in (0, 1):
            k = indices(nn[axis])
            block = np.empty((k.size, 2))
            block[:, axis] = k
            block[:, 1 - axis] = np.arange(k.size) % nn[1 - axis]
            for mode in (0, 1):
                i.append(block)
                n.append(np.broadcast_to(nn, block.shape))
                m.append(np.full(k.size, mode))
    return np.concatenate(i).astype(F), np.concatenate(n).astype(F), np.concatenate(m).astype(F)


def wrap_cases(sizes=(1, 3, 4, 7)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): i from −2n − 1 to 2n + 1 along one axis, the other inside, for both axes, sizes and modes."""
    return _wrap_blocks(sizes, 1, lambda size: np.arange(-2 * size - 1, 2 * size + 2))


# Integers exact in float32 (the probe passes floats), at the ends of "exact for every int": 2²⁴ and past it, where
# a float modulo goes wrong, to int32's ends.
FAR_INDICES = np.array([2**24, -(2**24), 2**24 + 2, -(2**24) - 2, -123456784, 10**9, 2**31 - 128, -(2**31),
                        -(2**31) + 128], dtype=np.float64)


def wrap_far(sizes=(1, 7, 1662, 16384)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): FAR_INDICES along each axis (the other inside), for each size, both modes."""
    return _wrap_blocks(sizes, 3, lambda size: FAR_INDICES)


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


def wrap_classes(i, n, mode) -> np.ndarray:
    """(N,) classes of wrap_texel inputs: the mode, and below 0, inside, at or past n (either axis)."""
    where = np.where((i < 0).any(axis=1), "i < 0", np.where((i >= n).any(axis=1), "i ≥ n", "0 ≤ i < n"))
    where = np.where((np.abs(i.astype(np.float64)) >= 2**24).any(axis=1), np.char.add(where, ", |i| ≥ 2²⁴"), where)
    return np.char.add(np.where(mode == 1, "clamp, ", "repeat, "), where)


def sample_edges(w: int, h: int) -> np.ndarray:
    """st one float32 ulp either side of every texel edge and centre from −1 to 2 (REPEAT's wrap points just
    below 0 and 1 among them), signed zeros: (±0, t), (s, ±0), and just below 0 and 1 by more than an ulp."""
    u = ulp_either_side(np.arange(-w, 2 * w + 1) / w)
    uc = ulp_either_side((np.arange(-w, 2 * w) + 0.5) / w)
    v = ulp_either_side(np.arange(-h, 2 * h + 1) / h)
    vc = ulp_either_side((np.arange(-h, 2 * h) + 0.5) / h)
    zeros = np.array([[0.0, 0.3], [-0.0, 0.3], [0.55, 0.0], [0.55, -0.0], [0.0, -0.0], [-0.0, 0.0], [-0.0, -0.0]])
    below = np.concatenate([JUST_BELOW_ZERO, 1.0 + JUST_BELOW_ZERO])
    zeros = np.concatenate([zeros, np.stack([below, np.full(below.size, 0.3)], 1),
                            np.stack([np.full(below.size, 0.55), below], 1)])
    rows = [np.stack([u, np.resize(vc, u.size)], 1), np.stack([uc, np.resize(v, uc.size)], 1),
            np.stack([np.resize(u[::-1], v.size), v], 1), zeros]
    return np.concatenate(rows).astype(F)


def sample_classes(st: np.ndarray, w: int, h: int, mode: np.ndarray) -> np.ndarray:
    """(N,) classes of sampler inputs: the wrap mode, and inside [0, 1]², below 0, above 1 (either axis);
    signed zeros apart."""
    where = np.where((st < 0).any(axis=1), "st < 0", np.where((st > 1).any(axis=1), "st > 1", "0 ≤ st ≤ 1"))
    where = np.where((st == 0).any(axis=1), "signed zeros", where)
    return np.char.add(np.where(mode == 1, "clamp, ", "repeat, "), where)


# --- 03_prefiltering ---------------------------------------------------------------------------------------


def level_inputs(dx, dy, size, bias, max_level) -> tuple[np.ndarray, np.ndarray]:
    """mip_level's two probe arguments: (dst_dx, dst_dy) and (size, bias, max_level), float32."""
    a0 = np.hstack([np.asarray(dx), np.asarray(dy)]).astype(F)
    a1 = np.column_stack([size, bias, max_level]).astype(F)
    return a0, a1


def axis_aligned_levels(size: int = 256, ks=range(-3, 11), biases=(0.0,), max_level: float = 8.0):
    """Derivatives along u or v only, ρ = 2^k texels exactly: λ = k + bias (then clamped), no legal range."""
    dx, dy, b = [], [], []
    for k in ks:
        for bias in biases:
            r = 2.0**k / size
            for d in (((r, 0), (0, 0)), ((0, 0), (0, -r)), ((0, r), (r / 4, 0)), ((-r, 0), (0, r / 2))):
                dx.append(d[0])
                dy.append(d[1])
                b.append(bias)
    n = len(b)
    return (np.array(dx, np.float64), np.array(dy, np.float64), np.full((n, 2), float(size)), np.array(b),
            np.full(n, max_level))


def mip_sampler_points(w: int, h: int, n: int = 600, extent: float = 1.0, lam_range=(-1.0, 7.0), seed: int = 21):
    """(st, λ) for sample_mip_nearest and sample_trilinear: random st (outside [0, 1] too) and λ, plus λ on
    the nearest-mip rounding points k + ½ and on integers, below 0 and beyond the last level."""
    rng = np.random.default_rng(seed)
    st = rng.uniform(-extent, 1 + extent, (n, 2))
    lam = rng.uniform(*lam_range, n)
    special = np.array([-4.0, -0.5, 0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.5, 5.0, 9.0, 40.0])
    st2 = rng.uniform(0, 1, (len(special), 2))
    return (np.concatenate([st, st2]).astype(F), np.concatenate([lam, special]).astype(F))


def rip_footprints(w: int, h: int, n: int = 500, seed: int = 5):
    """(st, dx, dy): axis-aligned footprints, u and v scales apart, from magnification to past the last level."""
    rng = np.random.default_rng(seed)
    st = rng.uniform(-1, 2, (n, 2))
    su, sv = 2.0 ** rng.uniform(-2, 7, n) / w, 2.0 ** rng.uniform(-2, 6, n) / h
    dx = np.column_stack([su, np.zeros(n)]) * rng.choice([-1, 1], (n, 1))
    dy = np.column_stack([np.zeros(n), sv])
    return st.astype(F), dx.astype(F), dy.astype(F)


def image(w: int, h: int, seed: int = 0) -> np.ndarray:
    """A random linear RGBA float32 image (GL layout) for the numpy hooks and the samplers."""
    return np.random.default_rng(seed).random((h, w, 4), dtype=np.float32)


# --- 03_prefiltering: the input classes random footprints miss ------------------------------------------------
# Every sampler that takes derivatives gets NaN, ±inf, ±0, tiny and huge values in each of the four derivative
# components (the others ordinary), footprints that are not axis-aligned (rotated, sheared), and values one float32
# ulp either side of the places where the formula switches (a level boundary, a texel edge).

SPECIAL_DERIVATIVES = (np.nan, np.inf, -np.inf, 0.0, -0.0, 1e-30, -1e-30, 1e-45, 1e30, -3e38)


def special_derivatives(base=((0.013, -0.004), (0.002, 0.021))) -> tuple[np.ndarray, np.ndarray]:
    """(dx, dy) float64, float32-representable: each special value in each of the four components of `base`,
    then two at once (NaN with ±inf, NaN in both of one axis), then all four NaN, infinite or zero."""
    b = np.asarray(base, np.float64).reshape(4)
    rows = []
    for k in range(4):
        for v in SPECIAL_DERIVATIVES:
            r = b.copy()
            r[k] = v
            rows.append(r)
    for i, j, vi, vj in ((0, 1, np.nan, np.inf), (2, 3, -np.inf, np.nan), (0, 2, np.nan, np.nan),
                         (1, 3, np.nan, np.nan), (0, 3, np.inf, -np.inf), (1, 2, 0.0, -0.0)):
        r = b.copy()
        r[i], r[j] = vi, vj
        rows.append(r)
    rows += [np.full(4, np.nan), np.full(4, np.inf), np.zeros(4), -np.zeros(4)]
    a = np.array(rows).astype(F).astype(np.float64)
    return a[:, :2], a[:, 2:]


def oblique_footprints(w: int, h: int, n: int = 400, seed: int = 41) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(st, dx, dy) float32: footprints rotated by any angle (the axes exactly too), sheared, anisotropic up to
    16:1, from magnification to past the last level: the texel-space Jacobian R(θ)·diag(a, b)·[[1, k], [0, 1]]."""
    rng = np.random.default_rng(seed)
    theta = np.concatenate([np.arange(8) * np.pi / 4, rng.uniform(0, 2 * np.pi, n - 8)])
    a = 2.0 ** rng.uniform(-2, 7, n)
    b = a / 2.0 ** rng.uniform(0, 4, n)
    shear = np.where(rng.random(n) < 0.5, rng.uniform(-2, 2, n), 0.0)
    c, s = np.cos(theta), np.sin(theta)
    # columns of J: ∂(u, v)/∂x and ∂(u, v)/∂y, in texels; then back to st units
    jx = np.column_stack([c * a, s * a])
    jy = np.column_stack([c * a * shear - s * b, s * a * shear + c * b])
    jx[np.abs(jx) < 1e-9 * a[:, None]] = 0.0  # the axes exactly
    jy[np.abs(jy) < 1e-9 * a[:, None]] = 0.0
    size = np.array([w, h], np.float64)
    st = rng.uniform(-1, 2, (n, 2))
    return st.astype(F), (jx / size).astype(F), (jy / size).astype(F)


def level_boundaries(q: int, name: str) -> np.ndarray:
    """λ one float32 ulp either side of where a mip sampler switches: k + ½ for nearest-mip, the integers k for
    trilinear (both within [−1, q + 1]), and on them exactly. float32."""
    ks = np.arange(-1, q + 2, dtype=np.float64) + (0.5 if name == "sample_mip_nearest" else 0.0)
    k32 = ks.astype(F)
    return np.concatenate([np.nextafter(k32, F(-np.inf)), k32, np.nextafter(k32, F(np.inf))])


def ulp_points(coord: np.ndarray) -> np.ndarray:
    """The float32 values one ulp below, at and one ulp above each coordinate."""
    c = np.asarray(coord, F)
    return np.concatenate([np.nextafter(c, F(-np.inf)), c, np.nextafter(c, F(np.inf))])


def texel_boundary_st(w: int, h: int) -> np.ndarray:
    """st one ulp either side of texel edges and centres (where bilinear's ⌊u − ½⌋ switches), at 0 and 1 and
    outside [0, 1], in each axis, the other on a random texel. float32 (N, 2)."""
    rng = np.random.default_rng(w * 17 + h)
    rows = []
    for axis, n in ((0, w), (1, h)):
        k = np.arange(-n - 1, 2 * n + 2, dtype=np.float64)
        edges = ulp_points(np.concatenate([k / n, (k + 0.5) / n]))
        other = rng.uniform(0, 1, len(edges))
        rows.append(np.column_stack([edges, other] if axis == 0 else [other, edges]))
    return np.concatenate(rows).astype(F)


def sat_images() -> dict[str, np.ndarray]:
    """Images for build_sat beyond [0, 1]: negative, signed, every texel just below a power of two (each box sum
    near the top of the table's range, 2⁶²), HDR (1e-3 … 1e4, and 1e30), tiny values, 1×1, 1×N and N×1.
    float32 (H, W, 4). (Not float32's own top, 3e38: a box's sum / scale would overflow float32 on the device.)"""
    rng = np.random.default_rng(51)
    top = np.ldexp(np.float32(1 - 2.0**-20), np.array([0, 3, -5, 20]))  # per channel, max|v| = 2^k (1 − 2⁻²⁰)
    return {
        "negative": -rng.random((9, 11, 4), dtype=F),
        "signed": rng.uniform(-1, 1, (13, 6, 4)).astype(F),
        "below a power of two": np.tile(top, (8, 15, 1)).astype(F) * np.array([1, -1, 1, 1], F),
        "1e30": (rng.random((4, 6, 4)) * 1e30).astype(F),
        "HDR": (10.0 ** rng.uniform(-3, 4, (10, 12, 4))).astype(F),
        "tiny": (rng.random((5, 7, 4)) * 1e-30).astype(F),
        "1x1": rng.random((1, 1, 4), dtype=F),
        "1xN": rng.random((1, 17, 4), dtype=F),
        "Nx1": rng.uniform(-2, 2, (19, 1, 4)).astype(F),
    }
