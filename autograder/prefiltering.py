"""What the 03_prefiltering tests share: expectations from `framework.oracles.prefiltering`, and hints that
name the mistake, from its diagnose functions (and `framework.oracles.pyramids` for the numpy hooks).

A diagnosis reads "<the first rejected input>. <the likely mistake>"; `reason` keeps the mistake, which
becomes the hint of every rejected input (the judge's message names the inputs itself).
"""

from __future__ import annotations

import numpy as np

from autograder import grids
from autograder.expect import ProbeFailure
from framework.oracles import prefiltering as oracle
from framework.oracles import pyramids
from framework.oracles.expect import Expectation, accepts

SAMPLER_TOL = 1e-4  # float32 bilinear weights (frac of st·size, |st·size| < 400) and GL's own pyramid: < 2e-5
LEVEL_HINT = ("λ = log2 ρ + bias with ρ = max(|(u_x, v_x)|, |(u_y, v_y)|) in texels (dst_dx · size), "
              "clamped to [0, max_level]")


def reason(diagnosis: str) -> str:
    """The mistake a diagnosis names, without its first input (the judge shows the inputs)."""
    head, sep, tail = diagnosis.partition(". ")
    return tail if sep else diagnosis


def check_level(probe, expect, dx, dy, size, bias, max_level, default_hint: str = LEVEL_HINT, hints=()):
    """mip_level on these inputs against dEQP's legal interval; the hint names the likely mistake."""
    a0, a1 = grids.level_inputs(dx, dy, size, bias, max_level)
    dx, dy = a0[:, :2].astype(np.float64), a0[:, 2:].astype(np.float64)  # what the hook is given
    exp = oracle.mip_lambda_expectation(dx, dy, size, bias, max_level)
    probed = probe("mip_level", a0, a1)
    hint = default_hint
    if not probed.not_implemented.any():
        ok = accepts(exp, probed.values[:, :1])
        diagnosis = oracle.diagnose_mip_level(dx, dy, size, bias, max_level, probed.values[:, 0], ok)
        if diagnosis:
            hint = reason(diagnosis)
    return expect("mip_level", exp, probed, {"dst_dx": dx, "dst_dy": dy, "size": size, "bias": bias,
                                             "max_level": max_level}, hints=list(hints), default_hint=hint)


def sampler_expectation(levels, st, lam, wrap, name: str, tol: float = SAMPLER_TOL) -> Expectation:
    """The oracle's sample; for nearest-mip at λ within rounding of k + ½ either level is legal."""
    st, lam = np.asarray(st, np.float64), np.asarray(lam, np.float64)
    wrap = np.broadcast_to(np.asarray(wrap, int), (len(st),))
    fn = oracle.sample_mip_nearest if name == "sample_mip_nearest" else oracle.sample_trilinear
    lows, highs = [], []
    for shift in ((-1e-5, 1e-5) if name == "sample_mip_nearest" else (0.0,)):
        v = np.zeros((len(st), 4))
        for m in np.unique(wrap):
            sel = wrap == m
            v[sel] = fn(levels, st[sel], lam[sel] + shift, int(m))
        lows.append(v)
        highs.append(v)
    value = np.zeros((len(st), 4))
    for m in np.unique(wrap):
        sel = wrap == m
        value[sel] = fn(levels, st[sel], lam[sel], int(m))
    low = np.minimum.reduce(lows) - tol
    high = np.maximum.reduce(highs) + tol
    return Expectation(value=value, low=low, high=high)


def check_sampler(probe, expect, name: str, image: np.ndarray, st, lam, wrap, tol: float = SAMPLER_TOL):
    """sample_mip_nearest or sample_trilinear on GL's pyramid of `image` (a power of two: GL's levels are then
    the exact 2×2 box, the oracle's), against the oracle; the hint names a level off by one or a missing blend."""
    levels = oracle.mip_pyramid(image)
    wrap = np.broadcast_to(np.asarray(wrap, np.float32), (len(st),)).copy()
    exp = sampler_expectation(levels, st, lam, wrap.astype(int), name, tol)
    probed = probe(name, st, lam, wrap, texture=image, mipmaps=True)
    hint = ("nearest level d = ⌈λ + ½⌉ − 1 (0 for λ ≤ ½), clamped to q = textureQueryLevels − 1, then bilinear "
            "in level d" if name == "sample_mip_nearest" else
            "λ clamped to [0, q]; bilinear in levels ⌊λ⌋ and min(⌊λ⌋ + 1, q), blended by frac λ")
    if not probed.not_implemented.any():
        bad = ~accepts(exp, probed.values)
        for m in np.unique(wrap.astype(int)):
            sel = (wrap.astype(int) == m) & bad
            if sel.any():
                d = oracle.diagnose_sampler(levels, np.asarray(st, np.float64)[sel], np.asarray(lam, np.float64)[sel],
                                            int(m), probed.values[sel], tol, name)
                if d and "differ by more" not in d:
                    hint = reason(d)
                    break
    return expect(name, exp, probed, {"st": st, "lambda": lam, "wrap": wrap}, default_hint=hint)


def rip_levels_nan_dropped(dx, dy, size, max_levels) -> np.ndarray:
    """The levels of a sample_rip that tests isnan after max(): GLSL's max() drops a NaN operand (llvmpipe's does),
    so a NaN in one of u_x, u_y leaves the other's level (NaN only when both are)."""
    with np.errstate(all="ignore"):
        m = np.fmax(np.abs(np.asarray(dx, np.float64)), np.abs(np.asarray(dy, np.float64))) * size
        lam = np.log2(m)
    return np.clip(np.where(np.isnan(lam), max_levels, lam), 0, max_levels)


def sample_rip(rip, st, dx, dy, wrap: int, levels=None) -> np.ndarray:
    """oracle.sample_rip, vectorised over the inputs (every level sampled at every st, then gathered); `levels`
    replaces oracle.rip_levels to give a known mistake's output."""
    qu, qv = len(rip[0]) - 1, len(rip) - 1
    h, w = rip[0][0].shape[:2]
    lam = (levels or oracle.rip_levels)(dx, dy, np.array([w, h], np.float64), np.array([qu, qv], np.float64))
    iu, iv = np.floor(lam[:, 0]).astype(int), np.floor(lam[:, 1]).astype(int)
    fu, fv = (lam[:, 0] - iu)[:, None], (lam[:, 1] - iv)[:, None]
    s = np.stack([np.stack([oracle.bilinear_level(lv, st, wrap) for lv in row]) for row in rip])  # (qv+1, qu+1, N, c)
    n = np.arange(len(st))

    def at(i, j):
        return s[np.minimum(j, qv), np.minimum(i, qu), n]

    return ((1 - fv) * ((1 - fu) * at(iu, iv) + fu * at(iu + 1, iv))
            + fv * ((1 - fu) * at(iu, iv + 1) + fu * at(iu + 1, iv + 1)))


def check_rip(probe, expect, image: np.ndarray, st, dx, dy, wrap, tol: float = SAMPLER_TOL):
    """sample_rip on the oracle's RIP map of `image`, against the oracle."""
    from framework.gpu.prefiltered import rip_atlas
    h, w = image.shape[:2]
    rip = oracle.rip_map(image)
    wrap = np.broadcast_to(np.asarray(wrap, np.float32), (len(st),)).copy()
    exp_v = np.zeros((len(st), 4))
    for m in np.unique(wrap.astype(int)):
        sel = wrap.astype(int) == m
        exp_v[sel] = sample_rip(rip, np.asarray(st, np.float64)[sel], np.asarray(dx, np.float64)[sel],
                                       np.asarray(dy, np.float64)[sel], int(m))
    exp = Expectation(value=exp_v, low=exp_v - tol, high=exp_v + tol)
    a2 = np.column_stack([wrap, np.full(len(st), w), np.full(len(st), h)]).astype(np.float32)
    probed = probe("sample_rip", st, np.hstack([dx, dy]).astype(np.float32), a2,
                   texture=rip_atlas(rip, w, h))  # the layout the framework uploads
    hints = [(np.zeros(len(st), bool), "")]
    if not probed.not_implemented.any():
        bad = ~accepts(exp, probed.values)
        if bad.any() and len(np.unique(wrap)) == 1:  # NaN tested after max(), which dropped it
            dropped = sample_rip(rip, np.asarray(st, np.float64)[bad], np.asarray(dx, np.float64)[bad],
                                 np.asarray(dy, np.float64)[bad], int(wrap[0]), levels=rip_levels_nan_dropped)
            same = np.abs(dropped - probed.values[bad][:, :4]).max(axis=1) <= tol
            if same.mean() > 0.8:
                mask = np.zeros(len(st), bool)
                mask[np.flatnonzero(bad)[same]] = True
                hints = [(mask, "a NaN derivative was dropped: GLSL's max() may drop a NaN operand (llvmpipe's does), "
                                "so test isnan on dst_dx and dst_dy before max(); NaN in u_x or u_y gives λ_u the "
                                "last level (the same for v)")]
        if bad.any() and len(np.unique(wrap)) == 1 and not hints[0][0].any():  # u's and v's levels swapped
            swapped = sample_rip(rip, np.asarray(st, np.float64)[bad], np.asarray(dx, np.float64)[bad][:, ::-1],
                                        np.asarray(dy, np.float64)[bad][:, ::-1], int(wrap[0]))
            if np.mean(np.abs(swapped - probed.values[bad]).max(axis=1) <= tol) > 0.8:
                hints = [(bad, "λ_u and λ_v are swapped: λ_u = log2 max(|u_x|, |u_y|) with u = s·w, "
                               "λ_v = log2 max(|v_x|, |v_y|) with v = t·h")]
    return expect("sample_rip", exp, probed, {"st": st, "dst_dx": dx, "dst_dy": dy, "wrap": wrap}, hints=hints,
                  default_hint="λ_u = log2 max(|u_x|, |u_y|), λ_v = log2 max(|v_x|, |v_y|) in texels, each clamped "
                               "to [0, count − 1]; bilinear in the four levels around (λ_u, λ_v), blended by "
                               "frac λ_u and frac λ_v")


def _levels(result) -> list[np.ndarray]:
    return [np.asarray(a) for a in result]


def check_pyramid(call, image: np.ndarray) -> list[np.ndarray]:
    """build_mip_pyramid(image) in the worker against the oracle; ProbeFailure naming the mistake."""
    levels = _levels(call("prefilter.py", "build_mip_pyramid", image))
    message = pyramids.diagnose_pyramid(image, levels)
    if message:
        raise ProbeFailure(message)
    return levels


def check_rip_map(call, image: np.ndarray) -> None:
    rip = call("prefilter.py", "build_rip_map", image)
    if not rip or not all(isinstance(row, list) for row in rip):
        raise ProbeFailure("build_rip_map must return a list of rows, each a list of levels (rip[j][i])")
    message = pyramids.diagnose_rip_map(image, rip)
    if message:
        raise ProbeFailure(message)


# --- summed-area tables ------------------------------------------------------------------------------------
# build_sat's contract (prefilter.py): an integer table (H+1, W+1, 4) of 64-bit sums of q = rint(image·scale),
# a zero first row and column, and scale (4,) float32. The GLSL probes read a table the grader builds here, in
# plain fixed point (one scale that fits these small test images), so sat_box and sample_sat are judged apart
# from the student's build_sat.

SAT_TOL = 1e-5  # exact integer sums; the float32 conversion, / scale and / area round thrice: < 4e-7 on [0, 1]


def grader_table(image: np.ndarray, scale: float = 2.0**24) -> tuple[np.ndarray, np.ndarray]:
    """A summed-area table by build_sat's contract for a small image in [−1, 1] (W·H ≤ 2^20, so every sum fits)."""
    img = np.asarray(image, np.float64)
    h, w, c = img.shape
    table = np.zeros((h + 1, w + 1, c), np.int64)
    table[1:, 1:] = np.rint(img * scale).astype(np.int64).cumsum(axis=0).cumsum(axis=1)
    return table.view(np.uint64), np.full(c, scale, np.float32)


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
    exp_v = np.stack([oracle.box_average(image, tuple(a), tuple(b)) for a, b in zip(lo, hi)])
    exp = Expectation(value=exp_v, low=exp_v - tol, high=exp_v + tol)
    args = [np.hstack([lo, hi]).astype(np.float32), np.tile(scale, (len(lo), 1))]
    probed = probe("sat_box", *args, texture=table)
    hint = ("the four corners table[y1, x1] − table[y0, x1] − table[y1, x0] + table[y0, x0], in 64-bit integers "
            "(carries and borrows), then / scale / the area")
    if not probed.not_implemented.any():
        d = oracle.diagnose_sat_box(image, lo, hi, probed.values, tol)
        if d and "differ by more" not in d:
            hint = reason(d)
    return expect("sat_box", exp, probed, {"lo": lo, "hi": hi}, default_hint=hint)


sat_footprints = oracle.sat_footprints  # the public tests call checks.sat_footprints


def check_sample_sat(probe, expect, image: np.ndarray, st, dx, dy, wrap, tol: float = SAT_TOL * 10):
    """sample_sat on the grader's table of `image`, against the oracle's exact average over the snapped box."""
    table, scale = grader_table(image)
    wrap = np.broadcast_to(np.asarray(wrap, np.float32), (len(st),)).copy()
    exp_v = np.zeros((len(st), 4))
    for m in np.unique(wrap.astype(int)):
        sel = wrap.astype(int) == m
        exp_v[sel] = oracle.sample_sat(image, np.asarray(st, np.float64)[sel], np.asarray(dx, np.float64)[sel],
                                       np.asarray(dy, np.float64)[sel], int(m))
    exp = Expectation(value=exp_v, low=exp_v - tol, high=exp_v + tol)
    probed = probe("sample_sat", st, np.hstack([dx, dy]).astype(np.float32), wrap, np.tile(scale, (len(st), 1)),
                   texture=table)
    size = np.array([image.shape[1], image.shape[0]], np.float64)
    lo, hi = oracle.sat_rectangle(np.asarray(st, np.float64), np.asarray(dx, np.float64), np.asarray(dy, np.float64), size)
    crosses = ((lo < 0) | (hi > size)).any(axis=1)
    edge_hint = {0: "WRAP_REPEAT: move lo into [0, size) and split the box where it crosses the right or top edge "
                    "(up to four boxes, each weighted by its area)",
                 1: "WRAP_CLAMP: keep the box's part inside the texture (at least the edge texel)"}
    hints = [(crosses & (wrap == m), edge_hint[m]) for m in (0, 1)]
    return expect("sample_sat", exp, probed, {"st": st, "dst_dx": dx, "dst_dy": dy, "wrap": wrap}, hints=hints,
                  default_hint="the footprint's rectangle: centre st·size, half-sizes (|u_x| + |u_y|, |v_x| + |v_y|)/2 "
                               "texels (at most size/2), corners ⌊c ∓ h + ½⌋, at least one texel; then sat_box")


def check_build_sat(call, image: np.ndarray, tol: float = SAT_TOL, boxes: int = 1500) -> None:
    """build_sat(image) in the worker: its table's box averages (computed as the GL device does, exactly in
    64-bit integers) against the exact float64 averages."""
    out = call("prefilter.py", "build_sat", image)
    h, w = image.shape[:2]
    if len(out) != 2:
        raise ProbeFailure(f"build_sat must return (table, scale); it returned {len(out)} value(s)")
    table, scale = (np.asarray(a) for a in out)
    if table.shape != (h + 1, w + 1, 4):
        raise ProbeFailure(f"build_sat on a {w}×{h} image: the table has shape {table.shape}, expected "
                           f"{(h + 1, w + 1, 4)}: a zero first row and column, then the sums")
    if table.dtype.kind not in "iu" or table.dtype.itemsize != 8:
        raise ProbeFailure(f"build_sat on a {w}×{h} image: the table is {table.dtype}, expected 64-bit integers "
                           "(np.uint64 or np.int64): a float32 table loses the small boxes far from the origin")
    if scale.shape != (4,) or not np.isfinite(scale).all() or (scale <= 0).any():
        raise ProbeFailure(f"build_sat: scale must be 4 positive finite numbers, got {scale!r}")
    if table[0].any() or table[:, 0].any():
        raise ProbeFailure(f"build_sat on a {w}×{h} image: the first row and column of the table must be zero "
                           "(table[y, x] sums the texels x' < x, y' < y)")
    lo, hi = sat_boxes(w, h, n=boxes, seed=w * 7 + h)
    got = oracle.sat_lookup(table, scale, lo, hi)
    exp = np.stack([oracle.box_average(image, tuple(a), tuple(b)) for a, b in zip(lo, hi)])
    # relative beyond 1: the device's float32 conversion and divisions round relative to the box's value (HDR)
    err = (np.abs(got.astype(np.float64) - exp) / np.maximum(1.0, np.abs(exp))).max(axis=1)
    if not np.isfinite(err).all() or err.max() > tol:
        err = np.nan_to_num(err, nan=np.inf)
        i = int(err.argmax())
        raise ProbeFailure(
            f"build_sat on a {w}×{h} image: the box [{lo[i, 0]}, {hi[i, 0]}) × [{lo[i, 1]}, {hi[i, 1]}) averages "
            f"{_vec(got[i])} from your table, expected {_vec(exp[i])}: {int((err > tol).sum())} of {len(lo)} boxes "
            f"off by more than {tol:g}·max(1, |average|) (worst {err.max():.3g}). table[y, x] = Σ over x' < x, y' < y of "
            "rint(image · scale), cumulative sums along both axes in 64-bit integers; scale a power of two, small "
            "enough that no box sum overflows, large enough for the precision")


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
    hints = [(np.zeros(len(uv), bool), "")]
    if not probed.not_implemented.any():
        hints = oracle.diagnose_seamless_gradients(uv, MAX_WIDTH, probed.values, accepts(exp, probed.values))
    c00, c10, c01 = oracle.quad_corners(uv, MAX_WIDTH)
    return expect("seamless_gradients", exp, probed,
                  {"uv": uv, "the quad's u at (0,0), (1,0), (0,1)": np.column_stack([c00[:, 0], c10[:, 0], c01[:, 0]]),
                   "case": np.array(oracle.SEAM_KINDS, dtype=object)[quads["kind"][q]]}, hints=hints,
                  default_hint="u1 = fract(u), u2 = fract(u + ½) − ½; the dFdx and dFdy of the one whose fwidth is "
                               "smaller; v's as they are")
