"""Checks of a mip pyramid or a RIP map a student's numpy hook built, against the float64 oracles of
`framework.oracles.prefiltering`, with a message that names the likely mistake (wrong level count or sizes,
sRGB-encoded values averaged, the odd row or column dropped, level 0 changed, a 4/3 size that is not).

Kept apart from `prefiltering.py` (the oracles themselves); the autograder's 03 tests and the project's tests
share them.
"""

from __future__ import annotations

import numpy as np

from framework.colour import linear_to_srgb, srgb_to_linear
from framework.oracles.prefiltering import box_reduce, mip_pyramid, rip_map

TOL = 2e-6  # float32: each level rounds once to float32 (≤ 6e-8 on [0, 1]); a chain of 12 levels stays < 1e-6


def _sizes(levels) -> list[tuple[int, ...]]:
    return [tuple(np.shape(lv)) for lv in levels]


def _drop_odd(a: np.ndarray, axis: int) -> np.ndarray:
    """The common mistake: pairs (2i, 2i+1) only, the odd last row or column dropped."""
    a = np.moveaxis(np.asarray(a, np.float64), axis, 0)
    n = a.shape[0]
    if n > 1:
        m = n // 2
        a = 0.5 * (a[0:2 * m:2] + a[1:2 * m:2])
    return np.moveaxis(a, 0, axis)


def _variant_pyramid(image: np.ndarray, reduce) -> list[np.ndarray]:
    levels = [np.asarray(image, np.float64)]
    while max(levels[-1].shape[:2]) > 1:  # until 1×1
        levels.append(reduce(levels[-1]))
    return levels


def _gamma(encode, decode, alpha_too: bool):
    def reduce(lv):
        out = np.asarray(decode(box_reduce(box_reduce(encode(lv), 0), 1)), np.float64)
        if not alpha_too:  # alpha is linear either way
            out[..., 3:] = box_reduce(box_reduce(lv, 0), 1)[..., 3:]
        return out
    return reduce


ENCODED = ("the levels average sRGB-encoded (gamma) values: average linear values (the image is linear "
           "already; encoding first, then decoding, darkens every level)")
_SRGB = (lambda a: linear_to_srgb(np.clip(a, 0, None)), srgb_to_linear)
_G22 = (lambda a: np.clip(a, 0, None) ** (1 / 2.2), lambda a: a ** 2.2)
VARIANTS = [(ENCODED, _gamma(*curve, alpha)) for curve in (_SRGB, _G22) for alpha in (False, True)] + [
    ("the odd last row or column is dropped: with n odd, child i covers [i·n/m, (i+1)·n/m] of the parent "
     "(2.5 texels), each parent texel weighted by its overlap, so no texel is lost",
     lambda lv: _drop_odd(_drop_odd(lv, 0), 1)),
]


def _close(got: list[np.ndarray], exp: list[np.ndarray], tol: float) -> list[bool]:
    return [np.shape(g) == np.shape(e) and bool(np.all(np.abs(np.asarray(g, np.float64) - e) <= tol))
            for g, e in zip(got, exp)]


def diagnose_pyramid(image: np.ndarray, levels: list[np.ndarray], tol: float = TOL) -> str:
    """'' when `levels` is the box-filter pyramid of `image` (GL's level sizes) to float32 precision, else one
    message: the first wrong level, where, and the mistake it looks like."""
    h, w = image.shape[:2]
    exp = mip_pyramid(image)
    sizes = _sizes(levels)
    want = _sizes(exp)
    if sizes != want:
        wrong = next((k for k, (a, b) in enumerate(zip(sizes, want)) if a != b), min(len(sizes), len(want)))
        got_k = sizes[wrong] if wrong < len(sizes) else "nothing"
        return (f"build_mip_pyramid on a {w}×{h} image: {len(levels)} levels, expected {len(exp)}; level {wrong} "
                f"has shape {got_k}, expected {want[wrong] if wrong < len(want) else 'no such level'} (H, W, 4): "
                "level k+1 is max(1, ⌊w/2⌋) × max(1, ⌊h/2⌋) of level k, down to 1×1 (the longer axis goes on "
                "halving after the shorter one reaches 1)")
    got = [np.asarray(g, np.float64) for g in levels]
    if not all(np.isfinite(g).all() for g in got):
        k = next(k for k, g in enumerate(got) if not np.isfinite(g).all())
        return f"build_mip_pyramid on a {w}×{h} image: level {k} holds NaN or infinite values"
    ok = _close(got, exp, tol)
    if all(ok):
        return ""
    k = ok.index(False)
    err = np.abs(got[k] - exp[k])
    y, x, c = np.unravel_index(int(np.argmax(err)), err.shape)
    head = (f"build_mip_pyramid on a {w}×{h} image: level {k} ({exp[k].shape[1]}×{exp[k].shape[0]}) texel (x={x}, "
            f"y={y}) channel {c}: got {got[k][y, x, c]:.6g}, expected {exp[k][y, x, c]:.6g} "
            f"(max error {err.max():.3g} > {tol:g})")
    if k == 0:
        return head + ". Level 0 is the image itself, unchanged"
    for text, reduce in VARIANTS:
        alt = _variant_pyramid(image, reduce)
        if all(_close(got[1:], alt[1:], 1e-4)):
            return f"{head}. {text}"
    # one level right from the level above (the student's own), but not from the image: a local mistake
    step = box_reduce(box_reduce(got[k - 1], 0), 1)
    if np.all(np.abs(got[k] - step) <= 1e-4):
        return head + ". This level is right from the level above it: an earlier level is wrong"
    return (head + ". Each level is the exact box average of the one above: 2×2 texels for even sizes; for an odd "
            "size n, child i averages [i·n/m, (i+1)·n/m] of the parent (m = ⌊n/2⌋), weighted by the overlaps")


def four_thirds(levels: list[np.ndarray]) -> float:
    """The pyramid's texels over level 0's (4/3 for 2^n × 2^n, less 1/(3·4^n))."""
    return sum(int(np.prod(np.shape(lv)[:2])) for lv in levels) / max(1, int(np.prod(np.shape(levels[0])[:2])))


def diagnose_rip_map(image: np.ndarray, rip: list[list[np.ndarray]], tol: float = TOL) -> str:
    """'' when `rip` is the RIP map of `image` (rip[j][i]: u halved i times, v j times) to float32 precision."""
    h, w = image.shape[:2]
    exp = rip_map(image)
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
