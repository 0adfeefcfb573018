"""Prefiltered textures built by the student's numpy hooks (03_prefiltering/prefilter.py) and uploaded to GL:
the mip pyramid as one texture with explicit levels, the RIP map as an atlas, the summed-area table (64-bit
integers) as two RGBA32UI textures of (W+1) × (H+1) texels, its low and its high 32-bit words. The pyramid and
the atlas are read by GL's own LINEAR (prefilter_support.glsl), with the sampler state of SAMPLERS; the
summed-area table with texelFetch (NEAREST: an integer texture must be, to be complete).

Every hook gets the image in GL's layout (row 0 = t = 0), linear float32, and its result is checked for shape
before upload, so a wrong size gets a message, not a garbled texture. A stub (NotImplementedError) uploads a
1×1 placeholder flagged `todo`: the fragments render magenta.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import moderngl
import numpy as np

from framework.errors import TexglError
from framework.hooks import NotImplementedHook, call_python

KINDS = {"mip_pyramid": "build_mip_pyramid", "rip_map": "build_rip_map", "sat": "build_sat"}


@dataclass(frozen=True)
class SamplerState:
    filter: tuple[int, int]  # (min, mag)
    repeat: bool  # REPEAT, else CLAMP_TO_EDGE


# What prefilter_support.glsl assumes of each texture's sampler (it says why, citing GL 4.6 §8.14): the renderer
# binds this state (Resources.sampler), the prober sets it on a mipmapped probe texture (PYRAMID_SAMPLER).
# The pyramid: textureLod at an integer level k under LINEAR_MIPMAP_NEAREST is LINEAR within level k alone;
# REPEAT, with CLAMP_TO_EDGE emulated per call. The atlas: LINEAR at level 0, every lookup kept within one
# rectangle's texel centres, so the wrap mode never applies.
PYRAMID_SAMPLER = SamplerState((moderngl.LINEAR_MIPMAP_NEAREST, moderngl.LINEAR), True)
SAMPLERS = {"mip_pyramid": PYRAMID_SAMPLER,
            "rip_map": SamplerState((moderngl.LINEAR, moderngl.LINEAR), False),
            "sat": SamplerState((moderngl.NEAREST, moderngl.NEAREST), False)}


def apply_sampler(tex: moderngl.Texture, state: SamplerState) -> None:
    """Set a texture's own sampler state (what a draw without a bound sampler object reads)."""
    tex.filter = state.filter
    tex.repeat_x = tex.repeat_y = state.repeat


@dataclass
class Prefiltered:
    kind: str
    texture: moderngl.Texture  # summed-area table: its low 32-bit words
    base_size: tuple[int, int]  # level 0's (w, h)
    max_level: int  # mip pyramid: its last level
    scale: tuple[float, float, float, float]  # summed-area table: build_sat's scale (table units per unit)
    todo: bool  # the builder is a stub
    texture_hi: moderngl.Texture | None = None  # summed-area table: its high 32-bit words


def level_sizes(w: int, h: int) -> list[tuple[int, int]]:
    """GL's mip level sizes: max(1, ⌊w/2^k⌋) × max(1, ⌊h/2^k⌋) until 1×1."""
    sizes = [(w, h)]
    while sizes[-1] != (1, 1):
        sizes.append((max(1, sizes[-1][0] // 2), max(1, sizes[-1][1] // 2)))
    return sizes


def rip_layout(w: int, h: int) -> tuple[tuple[int, int], list[list[tuple[int, int, int, int]]]]:
    """The atlas's size and each RIP level's rectangle (x, y, w, h), as prefilter_support.glsl's texgl_rip_rect:
    level (i, j) at x = Σ_{k<i} (max(1, w >> k) + 2) + 1, y = Σ_{k<j} (max(1, h >> k) + 2) + 1: each level within
    a gutter one texel wide (rip_atlas), so that GL's LINEAR at its edge reads REPEAT's wrapped texels."""
    ws = [max(1, w >> i) for i in range(w.bit_length())]
    hs = [max(1, h >> j) for j in range(h.bit_length())]
    xs = np.concatenate([[0], np.cumsum(np.add(ws, 2))]).astype(int)
    ys = np.concatenate([[0], np.cumsum(np.add(hs, 2))]).astype(int)
    rects = [[(int(xs[i]) + 1, int(ys[j]) + 1, ws[i], hs[j]) for i in range(len(ws))] for j in range(len(hs))]
    return (int(xs[-1]), int(ys[-1])), rects


def rip_atlas(rip: list[list[np.ndarray]], w: int, h: int) -> np.ndarray:
    """The RIP map's levels rip[j][i] laid out in one (H, W, 4) float32 atlas, as rip_layout places them, each
    with its gutter: the level's opposite edge (and corner) texels, as REPEAT wraps them."""
    (aw, ah), rects = rip_layout(w, h)
    atlas = np.zeros((ah, aw, 4), np.float32)
    for j, row in enumerate(rects):
        for i, (x, y, rw, rh) in enumerate(row):
            atlas[y - 1:y + rh + 1, x - 1:x + rw + 1] = np.pad(np.asarray(rip[j][i]), ((1, 1), (1, 1), (0, 0)),
                                                                  mode="wrap")
    return atlas


def _check(array, shape: tuple[int, ...], what: str, path: Path) -> np.ndarray:
    a = np.asarray(array)
    if a.shape != shape:
        raise TexglError(f"{what} has shape {a.shape}, expected {shape}", file=path)
    if not np.isfinite(a).all():
        raise TexglError(f"{what} holds NaN or infinite values", file=path)
    return np.ascontiguousarray(a, dtype=np.float32)


def upload_pyramid(gl: moderngl.Context, levels: list[np.ndarray], path: Path = Path("prefilter.py")) -> moderngl.Texture:
    h, w = levels[0].shape[:2]
    sizes = level_sizes(w, h)
    if len(levels) != len(sizes):
        raise TexglError(f"build_mip_pyramid returned {len(levels)} levels; a {w}×{h} image has {len(sizes)} "
                         "(halve each axis, ⌊n/2⌋ but at least 1, until 1×1)", file=path)
    data = [_check(lv, (sh, sw, 4), f"build_mip_pyramid's level {k}", path) for k, ((sw, sh), lv)
            in enumerate(zip(sizes, levels))]
    tex = gl.texture((w, h), 4, data[0].tobytes(), dtype="f4")
    tex.build_mipmaps(0, len(sizes) - 1)  # allocates every level (moderngl 5.13 has no texture storage call)
    for k, lv in enumerate(data[1:], start=1):
        tex.write(lv.tobytes(), level=k)
    apply_sampler(tex, SAMPLERS["mip_pyramid"])
    return tex


def upload_rip(gl: moderngl.Context, rip: list[list[np.ndarray]], w: int, h: int,
               path: Path = Path("prefilter.py")) -> moderngl.Texture:
    (aw, ah), rects = rip_layout(w, h)
    if len(rip) != len(rects) or any(len(row) != len(rects[0]) for row in rip):
        raise TexglError(f"build_rip_map returned {len(rip)} rows of {[len(r) for r in rip][:3]}… levels; "
                         f"a {w}×{h} image has {len(rects)} rows of {len(rects[0])}", file=path)
    checked = [[_check(rip[j][i], (rh, rw, 4), f"build_rip_map's rip[{j}][{i}]", path)
                for i, (_, _, rw, rh) in enumerate(row)] for j, row in enumerate(rects)]
    tex = gl.texture((aw, ah), 4, rip_atlas(checked, w, h).tobytes(), dtype="f4")
    apply_sampler(tex, SAMPLERS["rip_map"])
    return tex


def split_words(table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A 64-bit integer table (two's complement, any int64 or uint64 array) → its low and high 32-bit words,
    two uint32 arrays of the same shape."""
    t = np.ascontiguousarray(table).astype(np.uint64, copy=False)  # int64 → uint64 keeps the bits
    return (t & np.uint64(0xFFFFFFFF)).astype(np.uint32), (t >> np.uint64(32)).astype(np.uint32)


def upload_words(gl: moderngl.Context, words: np.ndarray) -> moderngl.Texture:
    """(H, W, 4) uint32 → an RGBA32UI texture (a `usampler2D`), NEAREST (an integer texture must be, to be complete)."""
    w = np.ascontiguousarray(words, dtype=np.uint32)
    tex = gl.texture((w.shape[1], w.shape[0]), 4, w.tobytes(), dtype="u4")
    apply_sampler(tex, SAMPLERS["sat"])
    return tex


def upload_sat(gl: moderngl.Context, table: np.ndarray, w: int, h: int,
               path: Path = Path("prefilter.py")) -> tuple[moderngl.Texture, moderngl.Texture]:
    """build_sat's table, (H+1, W+1, 4) 64-bit integers (uint64, or int64: the same bits), as two RGBA32UI
    textures: the low and the high 32-bit words."""
    a = np.asarray(table)
    if a.shape != (h + 1, w + 1, 4):
        raise TexglError(f"build_sat's table has shape {a.shape}, expected {(h + 1, w + 1, 4)}", file=path)
    if a.dtype not in (np.uint64, np.int64):
        raise TexglError(f"build_sat's table is {a.dtype}; it must hold 64-bit integers (np.uint64): the sums of "
                         "the quantised texels, modulo 2⁶⁴", file=path)
    lo, hi = split_words(a)
    return upload_words(gl, lo), upload_words(gl, hi)


def _check_scale(scale, path: Path) -> tuple[float, float, float, float]:
    s = _check(scale, (4,), "build_sat's scale", path).astype(np.float64)
    if (s <= 0).any():
        raise TexglError(f"build_sat's scale must be positive (table units per unit), got {s.tolist()}", file=path)
    return tuple(float(c) for c in s)


def build(gl: moderngl.Context, kind: str, image_gl: np.ndarray, hook_file: Path,
          debug_levels: list[np.ndarray] | None = None, call: Callable = call_python) -> Prefiltered:
    """Run the student's builder for `kind` on the image (GL layout) and upload its result.
    debug_levels: a pyramid given outright (the mip_debug texture), which replaces build_mip_pyramid.
    call: how the builder runs (`call_python`'s signature); the grader's GL worker passes one that asks the
    separate numpy-hook process, so no student Python runs beside GL."""
    h, w = image_gl.shape[:2]
    scale = (1.0, 1.0, 1.0, 1.0)
    tex_hi = None
    try:
        if kind == "mip_pyramid":
            levels = debug_levels if debug_levels is not None else call(hook_file, KINDS[kind], image_gl.copy())
            tex = upload_pyramid(gl, list(levels), hook_file)
        elif kind == "rip_map":
            tex = upload_rip(gl, call(hook_file, KINDS[kind], image_gl.copy()), w, h, hook_file)
        elif kind == "sat":
            result = call(hook_file, KINDS[kind], image_gl.copy())
            if not (isinstance(result, tuple) and len(result) == 2):
                raise TexglError("build_sat must return (table, scale)", file=hook_file)
            scale = _check_scale(result[1], hook_file)
            tex, tex_hi = upload_sat(gl, result[0], w, h, hook_file)
        else:
            raise ValueError(kind)
    except NotImplementedHook:
        if kind == "sat":  # the sampler types the shader declares: usampler2D
            zero = np.zeros((1, 1, 4), np.uint32)
            return Prefiltered(kind, upload_words(gl, zero), (w, h), 0, scale, True, upload_words(gl, zero))
        tex = gl.texture((1, 1), 4, np.zeros(4, np.float32).tobytes(), dtype="f4")
        return Prefiltered(kind, tex, (w, h), 0, scale, todo=True)
    return Prefiltered(kind, tex, (w, h), len(level_sizes(w, h)) - 1, scale, todo=False, texture_hi=tex_hi)
