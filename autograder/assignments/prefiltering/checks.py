"""What the 03_prefiltering tests share: expectations from the oracles (`oracles.load("prefiltering")`, and
`oracles.load("prefiltering.pyramids")` for the numpy hooks), on inputs the tests build. An expectation carries the usual
mistakes' outputs on the same inputs (a level off by one, log2 ρ² for log2 ρ, a missing clamp, a NaN dropped by
max(), a corner off by one texel, an area not divided…): the judge (autograder/expect.py) names the one a
rejected output matches, or gives the neutral hint. Each probe also labels its rows by input class (NaN
derivatives, λ beyond the last level, boxes across the edge…) for partial credit by class.
"""

from __future__ import annotations

import numpy as np

from autograder import oracles
from autograder.assignments.prefiltering import grids
from autograder.expect import ProbeFailure

oracle = oracles.load("prefiltering")
pyramids = oracles.load("prefiltering.pyramids")
references = oracles.load("prefiltering.sat")  # a hook's reference each: not shipped, replayed
grader_table = references.grader_table

SAMPLER_TOL = 1e-4  # float32 bilinear weights (frac of st·size, |st·size| < 400) and GL's own pyramid: < 2e-5
LEVEL_HINT = ("λ = log2 ρ + bias with ρ = max(|(u_x, v_x)|, |(u_y, v_y)|) in texels (dst_dx · size), "
              "clamped to [0, max_level]; GL accepts any λ within log2 max(m_u, m_v) … log2(m_u + m_v)")


# Every test of a hook also probes that hook's special input classes (NaN, ±inf, ±0, tiny and huge values in each
# derivative component, oblique footprints, λ and st one ulp around the boundaries): a hook wrong on a whole class
# then fails every one of its tests, and loses at least half of each (autograder/credit.py), so at least half of
# the hook's points, not just those of the one test that holds the class.


def _footprint_classes(w: int, h: int, seed: int):
    """(st, dx, dy) float32: each special derivative value in each component, then oblique footprints."""
    dx, dy = grids.special_derivatives(base=((2.0 / w, -0.3 / h), (0.4 / w, 3.0 / h)))
    st = np.random.default_rng(seed).uniform(-1, 2, (len(dx), 2))
    ost, odx, ody = grids.oblique_footprints(w, h, n=120, seed=seed)
    return (np.vstack([st, ost]).astype(np.float32), np.vstack([dx, odx]).astype(np.float32),
            np.vstack([dy, ody]).astype(np.float32))


def _level_classes_rows():
    """mip_level rows of the special classes: each special derivative value in each component (square and
    non-square sizes), oblique footprints, some with a bias."""
    rows = []
    for w, h in ((256, 256), (64, 512)):
        _, dx, dy = _footprint_classes(w, h, seed=w + h)
        n = len(dx)
        bias = np.where(np.arange(n) % 3 == 0, 1.25, 0.0)  # a bias on a third of them: the bias's class too
        rows.append((dx.astype(np.float64), dy.astype(np.float64), np.tile([float(w), float(h)], (n, 1)), bias,
                     np.full(n, float(np.log2(max(w, h))))))
    return tuple(np.concatenate(parts) for parts in zip(*rows))


def check_level(probe, expect, dx, dy, size, bias, max_level, default_hint: str = LEVEL_HINT, hints=()):
    """mip_level on these inputs (and the special classes) against dEQP's legal interval; the judge names the
    mistake an output matches."""
    n = len(dx)
    extra = _level_classes_rows()
    size, bias, max_level = (np.broadcast_to(np.asarray(a, np.float64), shape) for a, shape in
                             ((size, (n, 2)), (bias, (n,)), (max_level, (n,))))
    dx, dy, size, bias, max_level = (np.concatenate([np.asarray(a, np.float64), e]) for a, e in
                                     zip((dx, dy, size, bias, max_level), extra))
    hints = [(np.concatenate([np.asarray(m, bool), np.zeros(len(extra[0]), bool)]), t) for m, t in hints]
    a0, a1 = grids.level_inputs(dx, dy, size, bias, max_level)
    dx, dy = a0[:, :2].astype(np.float64), a0[:, 2:].astype(np.float64)  # what the hook is given
    size, bias, max_level = (a1[:, :2].astype(np.float64), a1[:, 2].astype(np.float64), a1[:, 3].astype(np.float64))
    exp = oracle.mip_lambda_expectation(dx, dy, size, bias, max_level)
    probed = probe("mip_level", a0, a1)
    return expect("mip_level", exp, probed, {"dst_dx": dx, "dst_dy": dy, "size": size, "bias": bias,
                                             "max_level": max_level}, hints=list(hints), default_hint=default_hint,
                  classes=oracle.level_classes(dx, dy, size, bias, max_level))


def check_sampler(probe, expect, name: str, image: np.ndarray, st, lam, wrap, tol: float = SAMPLER_TOL):
    """sample_mip_nearest or sample_trilinear on GL's pyramid of `image` (a power of two: GL's levels are then
    the exact 2×2 box, the oracle's), against the oracle; for nearest-mip at λ within rounding of k + ½ either
    level is legal."""
    levels = oracle.mip_pyramid(image)
    wrap = np.broadcast_to(np.asarray(wrap, np.float32), (len(st),))
    h, w = image.shape[:2]
    edge_st = grids.texel_boundary_st(w, h)  # the special classes: λ and st one ulp around the boundaries
    edge_lam = np.resize(grids.level_boundaries(len(levels) - 1, name), len(edge_st))
    st = np.vstack([np.asarray(st, np.float32), edge_st])
    lam = np.concatenate([np.asarray(lam, np.float32), edge_lam])
    wrap = np.concatenate([wrap, np.arange(len(edge_st)) % 2]).astype(np.float32)
    st64, lam64 = np.asarray(st, np.float32).astype(np.float64), np.asarray(lam, np.float32).astype(np.float64)
    exp = oracle.sampler_expectation(levels, st64, lam64, wrap.astype(int), name, tol)
    probed = probe(name, st, lam, wrap, texture=image, mipmaps=True)
    hint = ("nearest level d = ⌈λ + ½⌉ − 1 (0 for λ ≤ ½), clamped to q = textureQueryLevels − 1, then bilinear "
            "in level d" if name == "sample_mip_nearest" else
            "λ clamped to [0, q]; bilinear in levels ⌊λ⌋ and min(⌊λ⌋ + 1, q), blended by frac λ")
    return expect(name, exp, probed, {"st": st, "lambda": lam, "wrap": wrap}, default_hint=hint,
                  classes=oracle.sampler_classes(lam64, len(levels) - 1))


def check_rip(probe, expect, image: np.ndarray, st, dx, dy, wrap, tol: float = SAMPLER_TOL):
    """sample_rip on the oracle's RIP map of `image`, against the oracle."""
    from framework.gpu.prefiltered import rip_atlas
    h, w = image.shape[:2]
    rip = oracle.rip_map(image)
    wrap = np.broadcast_to(np.asarray(wrap, np.float32), (len(st),))
    est, edx, edy = _footprint_classes(w, h, seed=w * 3 + h)
    st, dx, dy = (np.vstack([np.asarray(a, np.float32), e]) for a, e in ((st, est), (dx, edx), (dy, edy)))
    wrap = np.concatenate([wrap, np.arange(len(est)) % 2]).astype(np.float32)
    exp = oracle.rip_expectation(rip, st.astype(np.float64), dx.astype(np.float64), dy.astype(np.float64),
                                 wrap.astype(int), tol)
    a2 = np.column_stack([wrap, np.full(len(st), w), np.full(len(st), h)]).astype(np.float32)
    probed = probe("sample_rip", st, np.hstack([dx, dy]), a2, texture=rip_atlas(rip, w, h))  # the framework's layout
    return expect("sample_rip", exp, probed, {"st": st, "dst_dx": dx, "dst_dy": dy, "wrap": wrap},
                  default_hint="λ_u = log2 max(|u_x|, |u_y|), λ_v = log2 max(|v_x|, |v_y|) in texels, each clamped "
                               "to [0, count − 1] (NaN → the last level); bilinear in the four levels around "
                               "(λ_u, λ_v), blended by frac λ_u and frac λ_v",
                  classes=oracle.derivative_classes(dx, dy))


def _levels(result) -> list[np.ndarray]:
    return [np.asarray(a, np.float64) for a in result]


def _sizes(levels) -> list[tuple[int, ...]]:
    return [tuple(np.shape(lv)) for lv in levels]


def _close(got: list[np.ndarray], exp: list[np.ndarray], tol: float) -> list[bool]:
    return [np.shape(g) == np.shape(e) and bool(np.all(np.abs(g - e) <= tol)) for g, e in zip(got, exp)]


def judge_pyramid(exp: list[np.ndarray], mistakes: list[tuple[str, list[np.ndarray]]], levels: list[np.ndarray],
                  tol: float = pyramids.TOL) -> str:
    """'' when `levels` is the pyramid `exp` (GL's level sizes) to float32 precision, else one message: the first
    wrong level, where, and the mistake (of `mistakes`, (hint, levels)) it matches."""
    h, w = exp[0].shape[:2]
    sizes, want = _sizes(levels), _sizes(exp)
    if sizes != want:
        wrong = next((k for k, (a, b) in enumerate(zip(sizes, want)) if a != b), min(len(sizes), len(want)))
        got_k = sizes[wrong] if wrong < len(sizes) else "nothing"
        return (f"build_mip_pyramid on a {w}×{h} image: {len(levels)} levels, expected {len(exp)}; level {wrong} "
                f"has shape {got_k}, expected {want[wrong] if wrong < len(want) else 'no such level'} (H, W, 4): "
                "level k+1 is max(1, ⌊w/2⌋) × max(1, ⌊h/2⌋) of level k, down to 1×1 (the longer axis goes on "
                "halving after the shorter one reaches 1)")
    if not all(np.isfinite(g).all() for g in levels):
        k = next(k for k, g in enumerate(levels) if not np.isfinite(g).all())
        return f"build_mip_pyramid on a {w}×{h} image: level {k} holds NaN or infinite values"
    ok = _close(levels, exp, tol)
    if all(ok):
        return ""
    k = ok.index(False)
    err = np.abs(levels[k] - exp[k])
    y, x, c = np.unravel_index(int(np.argmax(err)), err.shape)
    head = (f"build_mip_pyramid on a {w}×{h} image: level {k} ({exp[k].shape[1]}×{exp[k].shape[0]}) texel (x={x}, "
            f"y={y}) channel {c}: got {levels[k][y, x, c]:.6g}, expected {exp[k][y, x, c]:.6g} "
            f"(max error {err.max():.3g} > {tol:g})")
    if k == 0:
        return head + ". Level 0 is the image itself, unchanged"
    for text, alt in mistakes:
        if all(_close(levels[1:], alt[1:], 1e-4)):
            return f"{head}. {text}"
    if err.max() <= 1e-4:
        return head + (". Close, but not within float32 precision: compute each level in float64 from the one above, "
                       "round to float32 once")
    return (head + ". Each level is the exact box average of the one above: 2×2 texels for even sizes; for an odd "
            "size n, child i averages [i·n/m, (i+1)·n/m] of the parent (m = ⌊n/2⌋), weighted by the overlaps")


def check_pyramid(call, image: np.ndarray) -> list[np.ndarray]:
    """build_mip_pyramid(image) in the worker against the oracle; ProbeFailure naming the mistake."""
    levels = _levels(call("prefilter.py", "build_mip_pyramid", image))
    message = judge_pyramid(oracle.mip_pyramid(image), pyramids.pyramid_mistakes(image), levels)
    if message:
        raise ProbeFailure(message)
    return levels


def four_thirds(levels: list[np.ndarray]) -> float:
    """The pyramid's texels over level 0's (4/3 for 2^n × 2^n, less 1/(3·4^n))."""
    return sum(int(np.prod(np.shape(lv)[:2])) for lv in levels) / max(1, int(np.prod(np.shape(levels[0])[:2])))


def judge_rip_map(exp: list[list[np.ndarray]], rip: list[list[np.ndarray]], tol: float = pyramids.TOL) -> str:
    """'' when `rip` is the RIP map `exp` (rip[j][i]: u halved i times, v j times) to float32 precision."""
    h, w = exp[0][0].shape[:2]
    shape_got = [len(row) for row in rip]
    shape_exp = [len(row) for row in exp]
    if shape_got != shape_exp:
        return (f"build_rip_map on a {w}×{h} image: {len(rip)} rows of {sorted(set(shape_got))} levels, expected "
                f"{len(exp)} rows (⌊log2 h⌋ + 1) of {len(exp[0])} (⌊log2 w⌋ + 1): rip[j][i] has u halved i times "
                "and v halved j times")
    for j, (grow, erow) in enumerate(zip(rip, exp)):
        for i, (g, e) in enumerate(zip(grow, erow)):
            if np.shape(g) != e.shape:
                swapped = np.shape(g)[:2] == exp[min(i, len(exp) - 1)][min(j, len(exp[0]) - 1)].shape[:2]
                return (f"build_rip_map on a {w}×{h} image: rip[{j}][{i}] has shape {np.shape(g)}, expected "
                        f"{e.shape}: rip[j][i] halves u (the width, axis 1) i times and v (the height, axis 0) "
                        f"j times" + (": i and j are swapped" if swapped else ""))
            g = np.asarray(g, np.float64)
            if not np.all(np.abs(g - e) <= tol):
                err = np.abs(g - e)
                y, x, c = np.unravel_index(int(np.nanargmax(np.nan_to_num(err, nan=np.inf))), err.shape)
                return (f"build_rip_map on a {w}×{h} image: rip[{j}][{i}] texel (x={x}, y={y}) channel {c}: got "
                        f"{g[y, x, c]:.6g}, expected {e[y, x, c]:.6g}: each halving is the exact box filter of "
                        "build_mip_pyramid along one axis (odd sizes weighted by the overlaps)")
    return ""


def check_rip_map(call, image: np.ndarray) -> None:
    rip = call("prefilter.py", "build_rip_map", image)
    if not rip or not all(isinstance(row, list) for row in rip):
        raise ProbeFailure("build_rip_map must return a list of rows, each a list of levels (rip[j][i])")
    message = judge_rip_map(oracle.rip_map(image), rip)
    if message:
        raise ProbeFailure(message)


# --- summed-area tables ------------------------------------------------------------------------------------
# build_sat's contract (prefilter.py): an integer table (H+1, W+1, 4) of 64-bit sums of q = rint(image·scale),
# a zero first row and column, and scale (4,) float32. The GLSL probes read a table the grader builds here, in
# plain fixed point (one scale that fits these small test images), so sat_box and sample_sat are judged apart
# from the student's build_sat.

SAT_TOL = 1e-5  # exact integer sums; the float32 conversion, / scale and / area round thrice: < 4e-7 on [0, 1]


def sat_boxes(w: int, h: int, n: int = 1200, seed: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi): random boxes, then those on the edges: single texels in the corners, whole rows and columns,
    the whole texture, boxes touching x = 0, y = 0, x = w, y = h."""
    rng = np.random.default_rng(seed)
    lo = np.column_stack([rng.integers(0, w, n), rng.integers(0, h, n)])
    hi = np.column_stack([rng.integers(lo[:, 0] + 1, w + 1), rng.integers(lo[:, 1] + 1, h + 1)])
    edges = [((0, 0), (1, 1)), ((w - 1, h - 1), (w, h)), ((0, h - 1), (1, h)), ((w - 1, 0), (w, 1)),
             ((0, 0), (w, h)), ((0, 0), (w, 1)), ((0, 0), (1, h)), ((0, h - 1), (w, h)), ((w - 1, 0), (w, h)),
             ((1, 1), (w - 1, h - 1)), ((0, 2), (3, h)), ((2, 0), (w, 3))]
    e_lo, e_hi = np.array([e[0] for e in edges]), np.array([e[1] for e in edges])
    fits = (e_lo >= 0).all(axis=1) & (e_hi > e_lo).all(axis=1) & (e_hi <= [w, h]).all(axis=1)  # 1×N, tiny images
    return np.vstack([lo, e_lo[fits]]), np.vstack([hi, e_hi[fits]])


def check_sat_box(probe, expect, image: np.ndarray, lo: np.ndarray, hi: np.ndarray, tol: float = SAT_TOL):
    """sat_box on the grader's table of `image`, against the exact float64 box averages."""
    table, scale = grader_table(image)
    exp = oracle.sat_box_expectation(image, lo, hi, tol, table, scale)
    args = [np.hstack([lo, hi]).astype(np.float32), np.tile(scale, (len(lo), 1))]
    probed = probe("sat_box", *args, texture=table)
    return expect("sat_box", exp, probed, {"lo": lo, "hi": hi}, classes=oracle.sat_box_classes(lo),
                  default_hint="the four corners table[y1, x1] − table[y0, x1] − table[y1, x0] + table[y0, x0], in "
                               "64-bit integers (carries and borrows), then / scale / the area")


sat_footprints = oracle.sat_footprints  # the public tests call checks.sat_footprints


def check_sample_sat(probe, expect, image: np.ndarray, st, dx, dy, wrap, tol: float = SAT_TOL * 10):
    """sample_sat on the grader's table of `image`, against the oracle's exact average over the snapped box."""
    table, scale = grader_table(image)
    h, w = image.shape[:2]
    wrap = np.broadcast_to(np.asarray(wrap, np.float32), (len(st),))
    est, edx, edy = _footprint_classes(w, h, seed=w * 5 + h)
    away = oracle.sat_snap_distance(est, edx, edy, (w, h)) > 1e-3  # either texel is legal at a snapping point
    st, dx, dy = (np.vstack([np.asarray(a, np.float32), e[away]]) for a, e in ((st, est), (dx, edx), (dy, edy)))
    wrap = np.concatenate([wrap, np.arange(int(away.sum())) % 2]).astype(np.float32)
    st64, dx64, dy64 = (a.astype(np.float64) for a in (st, dx, dy))
    exp = oracle.sample_sat_expectation(image, st64, dx64, dy64, wrap.astype(int), tol)
    probed = probe("sample_sat", st, np.hstack([dx, dy]), wrap, np.tile(scale, (len(st), 1)), texture=table)
    size = np.array([image.shape[1], image.shape[0]], np.float64)
    return expect("sample_sat", exp, probed, {"st": st, "dst_dx": dx, "dst_dy": dy, "wrap": wrap},
                  classes=oracle.sample_sat_classes(st64, dx64, dy64, size, wrap.astype(int)),
                  default_hint="the footprint's rectangle: centre st·size, half-sizes (|u_x| + |u_y|, |v_x| + |v_y|)/2 "
                               "texels (NaN → 0, at most size/2), corners ⌊c ∓ h + ½⌋, at least one texel; then "
                               "sat_box")


def check_build_sat(call, image: np.ndarray, tol: float = SAT_TOL) -> None:
    """build_sat on `image` and on each of grids.sat_images' classes (negative, signed, just below a power of two,
    HDR, tiny, 1×1, 1×N, N×1), so that a builder wrong on a whole class fails every build_sat test."""
    for kind, img in [("", image)] + [(f" ({k})", v) for k, v in grids.sat_images().items()]:
        _check_build_sat(call, img, tol, kind)


def _check_build_sat(call, image: np.ndarray, tol: float, kind: str) -> None:
    """build_sat(image) in the worker: each texel's integer, recovered from the table by differences (exact modulo
    2⁶⁴, as the device's), over the scale, against the image (relative beyond 1, for HDR); and no box sum may
    overflow a signed 64-bit integer (Σ |q| < 2⁶³). `kind` names the image's class in messages."""
    out = call("prefilter.py", "build_sat", image)
    h, w = image.shape[:2]
    if len(out) != 2:
        raise ProbeFailure(f"build_sat must return (table, scale); it returned {len(out)} value(s)")
    table, scale = (np.asarray(a) for a in out)
    if table.shape != (h + 1, w + 1, 4):
        raise ProbeFailure(f"build_sat on a {w}×{h} image{kind}: the table has shape {table.shape}, expected "
                           f"{(h + 1, w + 1, 4)}: a zero first row and column, then the sums")
    if table.dtype.kind not in "iu" or table.dtype.itemsize != 8:
        raise ProbeFailure(f"build_sat on a {w}×{h} image{kind}: the table is {table.dtype}, expected 64-bit integers "
                           "(np.uint64 or np.int64): a float32 table loses the small boxes far from the origin")
    if scale.shape != (4,) or not np.isfinite(scale).all() or (scale <= 0).any():
        raise ProbeFailure(f"build_sat: scale must be 4 positive finite numbers, got {scale!r}")
    if table[0].any() or table[:, 0].any():
        raise ProbeFailure(f"build_sat on a {w}×{h} image{kind}: the first row and column of the table must be zero "
                           "(table[y, x] sums the texels x' < x, y' < y)")
    t = table.view(np.uint64)
    with np.errstate(over="ignore"):
        q = (t[1:, 1:] - t[:-1, 1:] - t[1:, :-1] + t[:-1, :-1]).view(np.int64)  # each texel's integer
    got = q.astype(np.float64) / np.asarray(scale, np.float64)
    img = np.asarray(image, np.float64)
    err = np.abs(got - img) / np.maximum(1.0, np.abs(img))
    law = ("table[y, x] = Σ over x' < x, y' < y of rint(image · scale), cumulative sums along both axes in 64-bit "
           "integers; scale a power of two, small enough that no box sum overflows, large enough for the precision")
    if not err.max() <= tol:
        y, x, c = np.unravel_index(int(np.argmax(np.nan_to_num(err, nan=np.inf))), err.shape)
        raise ProbeFailure(
            f"build_sat on a {w}×{h} image{kind}: texel (x={x}, y={y}) channel {c} reads {got[y, x, c]:.7g} from your table "
            f"(table[y+1, x+1] − table[y, x+1] − table[y+1, x] + table[y, x], / scale), expected {img[y, x, c]:.7g}: "
            f"{int((err > tol).sum())} of {err.size} values off by more than {tol:g}·max(1, |value|). {law}")
    total = np.abs(q.astype(np.float64)).sum(axis=(0, 1))
    if (total >= 2.0**63).any():
        c = int(np.argmax(total))
        raise ProbeFailure(
            f"build_sat on a {w}×{h} image{kind}: channel {c}'s integers sum to {total[c]:.4g} in magnitude, over 2⁶³: a "
            f"box sum overflows a signed 64-bit integer (scale {float(scale[c]):g} is too large). {law}")


def _vec(v) -> str:
    return "(" + ", ".join(f"{float(x):.6g}" for x in np.ravel(v)) + ")"


# --- the seam ------------------------------------------------------------------------------------------------


def check_seamless_gradients(probe, expect, quads):
    """seamless_gradients on quads of uv (oracle.seam_quads), laid out so that each 2×2 quad of the probe's target
    is one of them: dFdx and dFdy inside the hook see exactly that quad's steps."""
    from framework.probe import MAX_WIDTH

    uv, q = oracle.quad_inputs(quads, MAX_WIDTH)
    exp = oracle.seamless_gradients(uv, MAX_WIDTH)
    probed = probe("seamless_gradients", uv)
    c00, c10, c01 = oracle.quad_corners(uv, MAX_WIDTH)
    kinds = np.array(oracle.SEAM_KINDS, dtype=object)[quads["kind"][q]]
    return expect("seamless_gradients", exp, probed,
                  {"uv": uv, "the quad's u at (0,0), (1,0), (0,1)": np.column_stack([c00[:, 0], c10[:, 0], c01[:, 0]]),
                   "case": kinds}, classes=kinds.astype(str),
                  default_hint="u1 = fract(u), u2 = fract(u + ½) − ½; " + oracle.SEAM_PICK + "; v's as they are")
