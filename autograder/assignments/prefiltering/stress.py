"""03_prefiltering's stress groups: level selection, the mip and RIP samplers, the summed-area table's lookups, the
seam's gradients and the numpy builders, each on odd mip chains (1×1, 1×N, 3×5, 127×1 …) and inside its contract
(solutions/03_prefiltering/README.md, *Ranges*). The samplers read the oracle's pyramid (the renderer uploads the
builder's the same way), so their error is the sampling's alone; the builders are compared with the oracle's
prefix-integral pyramid and with exact box sums."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from framework.gpu.prefiltered import level_sizes, rip_atlas
from framework.hooks import SOLUTIONS, load_python
from autograder.assignments.prefiltering import oracle
from framework.probe import MAX_WIDTH
from framework.stress.inputs import EPS, F32, INF, reduced, texture, ulps, value_range
from framework.stress.model import Group

MIP_SIZES = ((1, 1), (1, 9), (3, 5), (127, 1), (64, 32))  # odd chains, 1×N and N×1, one ordinary
SPECIAL = np.array([0.0, -0.0, 1e-40, 1e-30, 1e30, 3e38, INF, -INF, np.nan])  # 1e-40: denormal
BIASES = np.array([-16.0, -1.5, 0.0, 0.5, 16.0])


def _stack(*a) -> np.ndarray:
    return np.column_stack(a).astype(np.float64)


def _per_wrap(fn, st: np.ndarray, wrap: np.ndarray) -> np.ndarray:
    """fn(st[sel], m, sel) for each wrap mode m, gathered into (N, 4)."""
    out = np.zeros((len(st), 4))
    for m in (0, 1):
        sel = wrap == m
        out[sel] = fn(st[sel], m, sel)
    return out


def _one_special(ordinary: np.ndarray) -> np.ndarray:
    """(len(SPECIAL)·k + 1, k): `ordinary` (k,) with each component in turn replaced by each special value, then
    every component special at once (NaN)."""
    rows = [np.where(np.arange(len(ordinary)) == c, v, ordinary) for c in range(len(ordinary)) for v in SPECIAL]
    return np.array(rows + [np.full(len(ordinary), np.nan)])


# --- mip_level ------------------------------------------------------------------------------------------------

def _footprints(n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rotated, sheared, anisotropic footprints in texels: ρ from 2⁻²⁰ to 2²⁰, any angle, anisotropy up to 64,
    on sizes from 1×1 to 4096×8192. Returns (dx, dy, size) in st units (float32-exact)."""
    rng = np.random.default_rng(seed)
    sizes = np.array(MIP_SIZES + ((4096, 8192),), float)[rng.integers(0, len(MIP_SIZES) + 1, n)]
    rho = 2.0 ** rng.uniform(-20, 20, n)
    a, shear = rng.uniform(0, 2 * np.pi, n), rng.uniform(-1.2, 1.2, n)
    k = 2.0 ** rng.uniform(0, 6, n)
    dx = rho[:, None] * np.column_stack([np.cos(a), np.sin(a)])
    dy = (rho / k)[:, None] * np.column_stack([-np.sin(a + shear), np.cos(a + shear)])
    return (dx / sizes).astype(F32), (dy / sizes).astype(F32), sizes


def _level_group(label: str, dx, dy, size, bias) -> Group:
    dx, dy = (np.asarray(a, F32).astype(np.float64) for a in (dx, dy))
    bias = np.asarray(bias, F32).astype(np.float64)
    max_level = np.array([len(level_sizes(int(w), int(h))) - 1 for w, h in size], float)
    ref = oracle.mip_lambda(dx, dy, size, bias, max_level)[:, None]
    args = [np.hstack([dx, dy]).astype(F32), np.column_stack([size, bias, max_level]).astype(F32)]
    return Group("mip_level", label, args, _stack(dx, dy, size, bias), ref, np.zeros_like(ref), max_level[:, None])


def mip_level_cases() -> list[Group]:
    """λ against float64 (levels): random rotated footprints with biases ±16; ρ on 2^k (λ on a level) one ulp either
    side; each derivative component 0, denormal, tiny, huge, ±∞ or NaN."""
    dx, dy, size = _footprints(3000, 1)
    bias = np.random.default_rng(2).choice(BIASES, len(dx))
    # ρ = 2^j texels along u on 64×32: λ = j + bias an integer (0 and max_level = 6 included), then ±1 ulp of ∂s/∂x
    j = np.arange(-18, 25)
    edge_dx = np.column_stack([ulps(2.0 ** j / 64), np.zeros(3 * len(j))])
    edge_bias = np.tile(np.resize(BIASES, len(j)), 3)
    specials = _one_special(np.array([3 / 64, 1 / 64, -1 / 128, 5 / 64]))
    sp_size = np.tile([64.0, 32.0], (len(specials), 1))
    return [_level_group("rotated, sheared footprints, ρ 2⁻²⁰ … 2²⁰ texels, bias ±16, 1×1 … 4096×8192",
                         dx, dy, size, bias),
            _level_group("ρ = 2^k texels ±1 ulp (λ on a level boundary), bias ±16", edge_dx,
                         np.zeros_like(edge_dx), np.tile([64.0, 32.0], (len(edge_dx), 1)), edge_bias),
            _level_group("a derivative 0, −0, denormal, 1e-30, 1e30, 3e38, ±∞, NaN", specials[:, :2],
                         specials[:, 2:], sp_size, np.zeros(len(specials)))]


# --- sample_mip_nearest, sample_trilinear ----------------------------------------------------------------------

def _lambdas(q: int) -> dict[str, np.ndarray]:
    k = np.arange(q + 1, dtype=float)
    return {"λ on and between levels, k and k + ½ ±1 ulp": ulps(np.concatenate([k, k + 0.5, k + 0.25])),
            "λ < 0, > q, ±1e30, ±∞": np.array([-1e30, -INF, -5.0, -1e-30, q + 1e-3, q + 7.0, 1e30, INF])}


def _nearest_levels(lam: np.ndarray, q: int) -> np.ndarray:
    """GL's d = ⌈λ + ½⌉ − 1 as float32 computes it (λ + ½ rounded: one ulp above k + ½ may round back to k + 1),
    as the λ the oracle is then given: the level d itself."""
    lam = np.clip(np.asarray(lam, F32), F32(0), F32(q))
    return np.where(lam > F32(0.5), np.ceil(lam + F32(0.5)) - F32(1), F32(0)).astype(np.float64)


def mip_sampler_cases(hook: str) -> list[Group]:
    """Each of MIP_SIZES' pyramids (the oracle's, float32) at texel edges ±1 ulp, st to 1e6 and to 1e30, against
    the oracle's sampler on the same pyramid (errors in units of the image's range)."""
    sampler = oracle.sample_mip_nearest if hook == "sample_mip_nearest" else oracle.sample_trilinear
    out = []
    for w, h in MIP_SIZES:
        img = texture(w, h, 3 * w + h)
        levels = [lv.astype(F32) for lv in oracle.mip_pyramid(img)]
        levels64 = [lv.astype(np.float64) for lv in levels]
        q = len(levels) - 1
        rng = np.random.default_rng(w * h)
        ku, kv = np.arange(-w, 2 * w + 1, max(1, w // 8)) / w, np.arange(-h, 2 * h + 1, max(1, h // 8)) / h
        uu, vv = np.meshgrid(ku, kv)
        st_sets = {"st on texel edges ±1 ulp": np.column_stack([ulps(uu.ravel()), ulps(vv.ravel())]),
                   "|st| to 1e6": rng.uniform(-1, 1, (300, 2)) * rng.choice([1e2, 1e4, 1e6], (300, 1)),
                   "|st| 1e7 … 1e30": np.array([[s * a, s * b] for s in (1e7, 1e10, 1e20, 1e30)
                                                for a, b in ((1, 0.3), (-1, 0.7), (0.37, -2.5))])}
        for lam_label, lams in _lambdas(q).items():
            for st_label, st in st_sets.items():
                st = np.tile(np.repeat(st.astype(F32), len(lams), axis=0), (2, 1))
                lam = np.tile(np.tile(lams.astype(F32), len(st) // (2 * len(lams))), 2)
                wrap = np.repeat([0, 1], len(st) // 2).astype(F32)
                at = _nearest_levels(lam, q) if hook == "sample_mip_nearest" else np.clip(lam, 0, q)
                ref = _per_wrap(lambda s, m, sel: sampler(levels64, s, at[sel], m), reduced(st, wrap), wrap)
                low, high, unit = value_range(img, len(st))
                out.append(Group(hook, f"{w}×{h}: {lam_label}; {st_label}", [st, lam, wrap],
                                 _stack(st, lam, wrap), ref, low, high, unit=unit, texture=levels))
    return out


# --- sample_rip ---------------------------------------------------------------------------------------------------

def _rip_footprints(w: int, h: int, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned (half of them) and rotated footprints, per axis from magnification to past the last level."""
    rng = np.random.default_rng(seed)
    su, sv = 2.0 ** rng.uniform(-3, 9, n) / w, 2.0 ** rng.uniform(-3, 9, n) / h
    a = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(0, 2 * np.pi, n))
    dx = np.column_stack([su * np.cos(a), sv * np.sin(a)])
    dy = np.column_stack([-su * np.sin(a), sv * np.cos(a)])
    return dx, dy


def rip_cases() -> list[Group]:
    """The oracle's RIP map of each of MIP_SIZES' images as the atlas, against the oracle's sample_rip on it."""
    out = []
    for w, h in MIP_SIZES:
        img = texture(w, h, 5 * w + h)
        rip = [[lv.astype(F32) for lv in row] for row in oracle.rip_map(img)]
        rip64 = [[lv.astype(np.float64) for lv in row] for row in rip]
        qu, qv = len(rip[0]) - 1, len(rip) - 1
        rng = np.random.default_rng(w + 7 * h)
        dx, dy = _rip_footprints(w, h, 400, w * h)
        edges_u = ulps(2.0 ** np.arange(-1, qu + 2) / w)
        edges_v = ulps(2.0 ** np.arange(-1, qv + 2) / h)
        eu, ev = (a.ravel() for a in np.meshgrid(edges_u, edges_v))
        special = _one_special(np.array([3 / w, 0.5 / h, -1 / w, 5 / h]))
        groups = {"rotated and axis-aligned footprints, st in [−1, 2]": (rng.uniform(-1, 2, (len(dx), 2)), dx, dy),
                  "λ_u, λ_v on level boundaries ±1 ulp": (rng.uniform(-1, 2, (len(eu), 2)),
                                                         np.column_stack([eu, 0 * eu]),
                                                         np.column_stack([0 * ev, ev])),
                  "a derivative 0, −0, denormal, 1e-30, 1e30, 3e38, ±∞, NaN": (
                      np.tile([[0.3, 0.6]], (len(special), 1)), special[:, :2], special[:, 2:]),
                  "|st| 1e2 … 1e30": (np.array([[s * a, s * b] for s in (1e2, 1e4, 1e6, 1e7, 1e10, 1e20, 1e30)
                                               for a, b in ((1, 0.3), (-1, 0.7), (0.37, -2.5))]),
                                     *_rip_footprints(w, h, 21, 3))}
        for label, (st, a, b) in groups.items():
            st, a, b = (np.tile(np.asarray(x, F32), (2, 1)) for x in (st, a, b))
            wrap = np.repeat([0, 1], len(st) // 2).astype(F32)
            a64, b64 = a.astype(np.float64), b.astype(np.float64)
            ref = _per_wrap(lambda s, m, sel: oracle.sample_rip(rip64, s, a64[sel], b64[sel], m),
                            reduced(st, wrap), wrap)
            low, high, unit = value_range(img, len(st))
            extra = np.column_stack([wrap, np.full(len(st), w), np.full(len(st), h)]).astype(F32)
            out.append(Group("sample_rip", f"{w}×{h}: {label}", [st, np.hstack([a, b]), extra],
                             _stack(st, a, b, wrap), ref, low, high, unit=unit, texture=rip_atlas(rip, w, h)))
    return out


# --- the summed-area table: sat_box, sample_sat, build_sat ----------------------------------------------------------

def sat_images(n: int, seed: int = 0) -> Iterator[tuple[str, np.ndarray]]:
    """n × n images whose tables are hard: noise, a ramp (sums that drift), an HDR quadrant (50), negative values
    (−4 … 60), and near-full-scale ones (every |texel| 1 − 2⁻²⁴, just below a power of two: the box sums reach
    W·H·2^e ≈ 2⁶², the scale's limit). Built one at a time (8192² is 1 GiB)."""
    rng = np.random.default_rng(seed)
    ramp = ((np.arange(n)[None, :] + np.arange(n)[:, None]) / (2 * n)).astype(F32)
    yield "noise in [0, 1]", rng.random((n, n, 4), dtype=F32)
    yield "ramp", np.repeat(ramp[..., None], 4, axis=2)
    hdr = rng.random((n, n, 4), dtype=F32)
    hdr[n // 2:, n // 2:] *= 50
    yield "HDR quadrant of 50", hdr
    del hdr
    yield "negative, −4 … 60", rng.uniform(-4, 60, (n, n, 4)).astype(F32)
    sign = np.where(rng.random((n, n, 4), dtype=F32) < 0.5, F32(-1), F32(1))
    yield "near full scale, ±(1 − 2⁻²⁴)", sign * F32(1 - 2.0**-24)


def sat_boxes(w: int, h: int, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) (n + 6, 2): small boxes anywhere (the hard case far from the origin: a small difference of huge
    corner sums), single texels, the far corner, the first row and column, the whole table."""
    rng = np.random.default_rng(seed)
    size = np.minimum(2 ** rng.integers(0, 9, (n, 2)), [w, h])
    lo = np.column_stack([rng.integers(0, w - size[:, 0] + 1), rng.integers(0, h - size[:, 1] + 1)])
    fixed_lo = [(0, 0), (w - 1, h - 1), (0, h - 1), (w - 1, 0), (0, 0), (w // 3, h // 3)]
    fixed_hi = [(w, h), (w, h), (w, h), (w, h), (1, 1), (w, h)]
    return np.vstack([lo, fixed_lo]), np.vstack([lo + size, fixed_hi])


def _box_means(img: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Exact-enough float64 averages (pairwise sums of each box, 1e-16 relative: not a prefix table, whose corner
    sums would lose what is measured)."""
    return np.stack([img[y0:y1, x0:x1].mean(axis=(0, 1), dtype=np.float64) for (x0, y0), (x1, y1) in zip(lo, hi)])


def sat_box_cases(sizes: tuple[int, ...] = (64,)) -> Iterator[Group]:
    """sat_box on the solution's table (build_sat has its own group) of each sat_images kind, against the box
    averages; errors in units of max|image|; the README's bound: 2⁻²¹·|average| + max|image|·W·H·2⁻⁶¹. One group
    at a time: an 8192² table is 2 GiB."""
    build_sat = load_python(SOLUTIONS / "03_prefiltering" / "prefilter.py").build_sat
    for n in sizes:
        for label, img in sat_images(n, n):
            table, scale = build_sat(img)
            lo, hi = sat_boxes(n, n, 400, n)
            ref = _box_means(img, lo, hi)
            biggest = float(np.abs(img).max())
            low, high = np.full(ref.shape, float(img.min())), np.full(ref.shape, float(img.max()))
            slack = 8 * EPS * biggest
            yield Group("sat_box", f"{n}×{n}, {label}", [np.hstack([lo, hi]).astype(F32), np.tile(scale, (len(lo), 1))],
                        _stack(lo, hi), ref, low - slack, high + slack, unit=biggest, texture=table)
            del table, img  # before the next image is made: at 8192² each is GiBs


def build_sat_cases(sizes: tuple[int, ...] = (1, 7, 64)) -> Iterator[Group]:
    """build_sat's table read back exactly (the four-corner sum in 64-bit integers, numpy's wrap-around) against the
    box averages, before any float32: only the quantisation is left (≤ ½·2⁻ᵉ, ≤ max|image|·W·H·2⁻⁶¹); plus
    1×N and N×1 images. In units of max|image|. One group at a time, each holding only its image."""
    shapes = [(n, n) for n in sizes] + [(1, 33), (33, 1)]
    for w, h in shapes:
        for label, square in sat_images(max(w, h), w * h):
            img = np.ascontiguousarray(square[:h, :w])
            lo, hi = sat_boxes(w, h, 200, w + h)

            def compute(call, img=img, lo=lo, hi=hi):
                table, scale = call("build_sat", img)
                t = np.asarray(table).view(np.int64) if np.asarray(table).dtype == np.uint64 else np.asarray(table)
                if t.shape != (img.shape[0] + 1, img.shape[1] + 1, 4):
                    raise ValueError(f"build_sat returned a table of shape {t.shape}")
                with np.errstate(over="ignore"):
                    s = t[hi[:, 1], hi[:, 0]] - t[lo[:, 1], hi[:, 0]] - t[hi[:, 1], lo[:, 0]] + t[lo[:, 1], lo[:, 0]]
                area = ((hi[:, 0] - lo[:, 0]) * (hi[:, 1] - lo[:, 1]))[:, None]
                return s.astype(np.float64) / np.asarray(scale, np.float64) / area

            ref = _box_means(img, lo, hi)
            biggest = float(np.abs(img).max()) or 1.0  # a black image (the 1×1 ramp): absolute
            slack = 8 * EPS * biggest
            yield Group("build_sat", f"{w}×{h}, {label}", [], _stack(lo, hi), ref,
                        np.full(ref.shape, float(img.min()) - slack), np.full(ref.shape, float(img.max()) + slack),
                        unit=biggest, compute=compute)
            del img, square, compute


def sample_sat_cases() -> list[Group]:
    """The solution's table (an input here: build_sat is tested on its own) of a 64×64 HDR, partly negative
    image; footprints from one texel to the whole texture at st in [−1, 2] (away from the snapping points, where
    float32 may pick either texel), far st up to 1e30 (1e6 is issue 12's NaN), and special derivatives; dyadic
    values where the snapping is exact in float32 too."""
    w = h = 64
    img = texture(w, h, 12)
    table, scale = load_python(SOLUTIONS / "03_prefiltering" / "prefilter.py").build_sat(img)
    st, dx, dy = oracle.sat_footprints(w, h, n=600, seed=4)
    special = np.array([0.0, 1e-40, 1e-30, 1e30, INF, -INF, np.nan], F32)
    sd = np.array([(a, b) for a in special for b in special], F32)
    specials = (np.tile([[5 / 64 + 1 / 256, 0.3]], (len(sd), 1)), sd, sd[::-1])
    far_st = np.array([[s * a, b] for s in (1e6, 1e7, 1e10, 1e20, 1e30) for a, b in ((1, 0.3), (-1, 0.5))])
    far = (far_st, np.tile([[3 / 64, 0]], (len(far_st), 1)), np.tile([[0, 5 / 64]], (len(far_st), 1)))
    out = []
    for label, (s, x, y) in {"st in [−1, 2], footprints 1 texel … whole": (st, dx, dy),
                             "derivatives 0, denormal, tiny, huge, ±inf, NaN": specials,
                             "|s| 1e6 … 1e30": far}.items():
        s, x, y = (np.tile(np.asarray(a, F32), (2, 1)) for a in (s, x, y))
        wrap = np.repeat([0, 1], len(s) // 2).astype(F32)
        red = reduced(s, wrap)
        ref = np.concatenate([oracle.sample_sat(img, red[wrap == m], x[wrap == m].astype(np.float64),
                                                y[wrap == m].astype(np.float64), m) for m in (0, 1)])
        low, high, unit = value_range(img, len(s))
        out.append(Group("sample_sat", label, [s, np.hstack([x, y]), wrap, np.tile(scale, (len(s), 1))],
                         _stack(s, x, y, wrap), ref, low, high, unit=unit, texture=table))
    return out


# --- the numpy pyramids ---------------------------------------------------------------------------------------------

BUILDER_SIZES = ((1, 1), (1, 9), (9, 1), (3, 5), (127, 1), (1, 127), (257, 3), (64, 32))


def _builder_images(w: int, h: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(w * 1000 + h)
    return {"HDR, negative (−4 … 60)": texture(w, h, w + 2 * h),
            "huge, ±3e38": (rng.choice([-1, 1], (h, w, 4)) * rng.uniform(2.9e38, 3.4e38, (h, w, 4))).astype(F32),
            "tiny, 1e-38 … 1e-30": (10.0 ** rng.uniform(-38, -30, (h, w, 4))).astype(F32)}


def _flat(levels) -> np.ndarray:
    """The levels' texels as rows (N, 4), level after level."""
    return np.concatenate([np.asarray(lv, np.float64).reshape(-1, 4) for lv in levels])


def _positions(levels, tags) -> np.ndarray:
    """(N, len(tag) + 2): each texel's level tag and its (x, y), as the rows of _flat."""
    rows = []
    for tag, lv in zip(tags, levels):
        y, x = np.mgrid[:lv.shape[0], :lv.shape[1]]
        rows.append(np.column_stack([np.tile(tag, (x.size, 1)), x.ravel(), y.ravel()]))
    return np.vstack(rows).astype(np.float64)


def pyramid_cases(hook: str) -> list[Group]:
    """build_mip_pyramid or build_rip_map on BUILDER_SIZES' odd, 1×N and N×1 images, HDR and negative, near
    float32's largest and smallest normal values, against the oracle's prefix-integral box filter; relative to
    max|image|. Sizes that differ from GL's level sizes are an error (no rows to compare)."""
    out = []
    for w, h in BUILDER_SIZES:
        for label, img in _builder_images(w, h).items():
            if hook == "build_mip_pyramid":
                levels = oracle.mip_pyramid(img)
                tags = [(w, h, k) for k in range(len(levels))]
                flatten = lambda r: r  # noqa: E731
            else:
                rip = oracle.rip_map(img)
                levels = [lv for row in rip for lv in row]
                tags = [(w, h, i, j) for j, row in enumerate(rip) for i in range(len(row))]
                flatten = lambda r: [lv for row in r for lv in row]  # noqa: E731
            shapes = [lv.shape for lv in levels]

            def compute(call, img=img, shapes=shapes, flatten=flatten):
                got = flatten(call(hook, img))
                if [np.shape(lv) for lv in got] != shapes:
                    raise ValueError(f"{hook} returned levels of shapes {[np.shape(lv) for lv in got][:4]}…, "
                                     f"expected {shapes[:4]}…")
                return _flat(got)

            ref = _flat(levels)
            biggest = float(np.abs(img).astype(np.float64).max())
            low, high = np.full(ref.shape, float(img.min())), np.full(ref.shape, float(img.max()))
            slack = 4 * EPS * biggest
            out.append(Group(hook, f"{w}×{h}, {label}", [], _positions(levels, tags), ref, low - slack,
                             high + slack, unit=biggest, compute=compute))
    return out


# --- seamless_gradients -----------------------------------------------------------------------------------------

def seamless_cases() -> list[Group]:
    """seam_quads (the seam along x, along y, at a corner, the half turn, neither) at several step sizes and up to
    10⁶ turns; errors relative to max(|u|, |v|, 1) of the quad (float32's own rounding of the inputs scales so)."""
    out = []
    for label, turns, steps in (("u within ±1 turn, steps 2e-3 … 0.2", 1, (2e-3, 0.2)),
                                ("u within ±1 turn, steps 1e-6 … 1e-3", 1, (1e-6, 1e-3)),
                                ("u up to 10³ turns", 1000, (2e-3, 0.2)),
                                ("u up to 10⁶ turns", 10**6, (2e-3, 0.2))):
        quads = oracle.seam_quads(MAX_WIDTH // 2, seed=turns, turns=turns, steps=steps)
        uv, _ = oracle.quad_inputs(quads, MAX_WIDTH)
        exp = oracle.seamless_gradients(uv, MAX_WIDTH)
        corners = np.stack(list(oracle.quad_corners(uv, MAX_WIDTH)))
        scale = np.maximum(np.abs(corners).max(axis=(0, 2)), 1.0)[:, None]
        bound = np.array([0.5, INF, 0.5, INF]) + 16 * EPS * scale
        out.append(Group("seamless_gradients", label, [uv], uv.astype(np.float64), exp.value, -bound, bound,
                         unit=scale))
    return out


STRESS = {
    "mip_level": mip_level_cases,
    "sample_mip_nearest": lambda: mip_sampler_cases("sample_mip_nearest"),
    "sample_trilinear": lambda: mip_sampler_cases("sample_trilinear"),
    "sample_rip": rip_cases,
    "sat_box": sat_box_cases,
    "sample_sat": sample_sat_cases,
    "seamless_gradients": seamless_cases,
    "build_mip_pyramid": lambda: pyramid_cases("build_mip_pyramid"),
    "build_rip_map": lambda: pyramid_cases("build_rip_map"),
    "build_sat": build_sat_cases,
}
# The summed-area table's precision claim, measured up to 8192² (GiBs, minutes: the full run only)
LARGE = {"sat_box": lambda: sat_box_cases((4096, 8192)), "build_sat": lambda: build_sat_cases((4096, 8192))}
