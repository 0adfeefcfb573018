"""The usual wrong mip pyramids, built from the image (inputs only): sRGB-encoded values averaged, the odd row
or column dropped. The autograder (autograder/assignments/prefiltering/checks.py) compares a student's pyramid with the oracle's
(`autograder.assignments.prefiltering.oracle.mip_pyramid`) and with these, to name the mistake.
"""

from __future__ import annotations

import numpy as np

from framework.colour import linear_to_srgb, srgb_to_linear
from autograder.assignments.prefiltering.oracle import box_reduce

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


def pyramid_mistakes(image: np.ndarray) -> list[tuple[str, list[np.ndarray]]]:
    """The usual wrong pyramids of `image` (sRGB-encoded averages, the odd row dropped), (hint, levels) each."""
    return [(text, _variant_pyramid(image, reduce)) for text, reduce in VARIANTS]
