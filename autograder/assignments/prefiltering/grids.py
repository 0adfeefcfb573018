"""03_prefiltering's probe inputs: level selection's derivatives (axis-aligned powers of two, special values in each
component, oblique and sheared footprints), λ one ulp either side of where a mip sampler switches, st at texel
boundaries, RIP footprints, images for the numpy builders and the summed-area table beyond [0, 1]. float32."""

from __future__ import annotations

import numpy as np

from autograder.grids import F, image  # noqa: F401  (image: the tests read them here too)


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
