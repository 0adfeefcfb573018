"""Where the samples go: the pattern (the student's numpy hook), the adaptive grids, and the projection that moves
a pixel's sample point to a sub-pixel offset."""

from __future__ import annotations

import math

import numpy as np

from framework.camera import view_projection
from framework.errors import TexglError

PATTERNS = "06_antialiasing/patterns.py"


def offset_projection(camera, size: tuple[int, int], offset) -> np.ndarray:
    """The camera's world → clip matrix shifted so that each pixel (x, y) samples the scene at (x, y) + offset
    (offset in [0, 1)², y up) instead of its centre (x + ½, y + ½): the image moves by ½ − offset pixels."""
    w, h = size
    shift = np.eye(4)
    shift[0, 3] = 2.0 * (0.5 - float(offset[0])) / w  # NDC spans 2 over w pixels; × clip w (the matrix product)
    shift[1, 3] = 2.0 * (0.5 - float(offset[1])) / h
    return shift @ view_projection(camera, w / h)


def grid(resources, level: int) -> np.ndarray:
    """Adaptive level `level`: the student's regular 2^level × 2^level pattern, put in the order adaptive_level
    reads it (sample k = j·m + i: rows of increasing y, each of increasing x)."""
    m = 1 << level
    out = _checked(resources, "regular_pattern", m, m * m, 0)[0]
    return out[np.lexsort((out[:, 0], out[:, 1]))]


class PatternTodo(Exception):
    """The pattern hook is still its stub: the frame renders magenta (the resolve pass says so)."""


def _checked(resources, pattern: str, n: int, count: int, seed: int, pixels: int = 1) -> np.ndarray:
    """(pixels, count, 2): the student's hook's pattern for `pixels` pixels, its shape and range checked."""
    from framework.hooks import NotImplementedHook

    try:
        out = np.asarray(resources.run_python_hook(PATTERNS, pattern, n, pixels, seed), dtype=np.float64)
    except NotImplementedHook:
        raise PatternTodo(pattern) from None
    if out.shape != (pixels, count, 2):
        raise TexglError(f"{pattern}({n}, {pixels}, {seed}) returned shape {out.shape}, expected ({pixels}, {count}, 2)",
                         where=PATTERNS)
    if not np.isfinite(out).all() or (out < 0).any() or (out >= 1).any():
        raise TexglError(f"{pattern}: positions must be finite and in [0, 1)", where=PATTERNS)
    return out


def pattern(resources, aa) -> np.ndarray:
    """(tile², K, 2): the scene's patterns from the student's hook, one for each pixel of a tile × tile block
    (every pass offsets the whole image; with tile > 1 each pass is masked to one class of pixels)."""
    n = math.isqrt(aa.samples) if aa.pattern in ("regular", "jittered") else aa.samples
    return _checked(resources, f"{aa.pattern}_pattern", n, aa.samples, aa.seed, aa.tile * aa.tile)
