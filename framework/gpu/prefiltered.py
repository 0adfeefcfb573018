"""Prefiltered textures built by the student's numpy hooks (03_prefiltering/prefilter.py) and uploaded to GL:
the mip pyramid as one texture with explicit levels, the RIP map as an atlas, the summed-area table as an
RGBA32F texture of (W+1) × (H+1) texels. Hooks read them with texelFetch; the sampler's state does not matter.

Every hook gets the image in GL's layout (row 0 = t = 0), linear float32, and its result is checked for shape
before upload, so a wrong size gets a message, not a garbled texture. A stub (NotImplementedError) uploads a
1×1 placeholder flagged `todo`: the fragments render magenta.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import moderngl
import numpy as np

from framework.errors import TexglError
from framework.hooks import NotImplementedHook, call_python

KINDS = {"mip_pyramid": "build_mip_pyramid", "rip_map": "build_rip_map", "sat": "build_sat"}


@dataclass
class Prefiltered:
    kind: str
    texture: moderngl.Texture
    base_size: tuple[int, int]  # level 0's (w, h)
    max_level: int  # mip pyramid: its last level
    offset: tuple[float, float, float, float]  # summed-area table
    todo: bool  # the builder is a stub


def level_sizes(w: int, h: int) -> list[tuple[int, int]]:
    """GL's mip level sizes: max(1, ⌊w/2^k⌋) × max(1, ⌊h/2^k⌋) until 1×1."""
    sizes = [(w, h)]
    while sizes[-1] != (1, 1):
        sizes.append((max(1, sizes[-1][0] // 2), max(1, sizes[-1][1] // 2)))
    return sizes


def rip_layout(w: int, h: int) -> tuple[tuple[int, int], list[list[tuple[int, int, int, int]]]]:
    """The atlas's size and each RIP level's rectangle (x, y, w, h), as prefilter_support.glsl's texgl_rip_rect:
    level (i, j) at x = Σ_{k<i} max(1, w >> k), y = Σ_{k<j} max(1, h >> k)."""
    ws = [max(1, w >> i) for i in range(w.bit_length())]
    hs = [max(1, h >> j) for j in range(h.bit_length())]
    xs = np.concatenate([[0], np.cumsum(ws)]).astype(int)
    ys = np.concatenate([[0], np.cumsum(hs)]).astype(int)
    rects = [[(int(xs[i]), int(ys[j]), ws[i], hs[j]) for i in range(len(ws))] for j in range(len(hs))]
    return (int(xs[-1]), int(ys[-1])), rects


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
    return tex


def upload_rip(gl: moderngl.Context, rip: list[list[np.ndarray]], w: int, h: int,
               path: Path = Path("prefilter.py")) -> moderngl.Texture:
    (aw, ah), rects = rip_layout(w, h)
    if len(rip) != len(rects) or any(len(row) != len(rects[0]) for row in rip):
        raise TexglError(f"build_rip_map returned {len(rip)} rows of {[len(r) for r in rip][:3]}… levels; "
                         f"a {w}×{h} image has {len(rects)} rows of {len(rects[0])}", file=path)
    atlas = np.zeros((ah, aw, 4), np.float32)
    for j, row in enumerate(rects):
        for i, (x, y, rw, rh) in enumerate(row):
            atlas[y:y + rh, x:x + rw] = _check(rip[j][i], (rh, rw, 4), f"build_rip_map's rip[{j}][{i}]", path)
    tex = gl.texture((aw, ah), 4, atlas.tobytes(), dtype="f4")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return tex


def upload_sat(gl: moderngl.Context, table: np.ndarray, w: int, h: int, path: Path = Path("prefilter.py")):
    t = _check(table, (h + 1, w + 1, 4), "build_sat's table", path)
    tex = gl.texture((w + 1, h + 1), 4, t.tobytes(), dtype="f4")
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return tex


def build(gl: moderngl.Context, kind: str, image_gl: np.ndarray, hook_file: Path,
          debug_levels: list[np.ndarray] | None = None) -> Prefiltered:
    """Run the student's builder for `kind` on the image (GL layout) and upload its result.
    debug_levels: a pyramid given outright (the mip_debug texture), which replaces build_mip_pyramid."""
    h, w = image_gl.shape[:2]
    offset = (0.0, 0.0, 0.0, 0.0)
    try:
        if kind == "mip_pyramid":
            levels = debug_levels if debug_levels is not None else call_python(hook_file, KINDS[kind], image_gl.copy())
            tex = upload_pyramid(gl, list(levels), hook_file)
        elif kind == "rip_map":
            tex = upload_rip(gl, call_python(hook_file, KINDS[kind], image_gl.copy()), w, h, hook_file)
        elif kind == "sat":
            result = call_python(hook_file, KINDS[kind], image_gl.copy())
            if not (isinstance(result, tuple) and len(result) == 2):
                raise TexglError("build_sat must return (table, offset)", file=hook_file)
            tex = upload_sat(gl, result[0], w, h, hook_file)
            offset = tuple(float(c) for c in _check(result[1], (4,), "build_sat's offset", hook_file))
        else:
            raise ValueError(kind)
    except NotImplementedHook:
        tex = gl.texture((1, 1), 4, np.zeros(4, np.float32).tobytes(), dtype="f4")
        return Prefiltered(kind, tex, (w, h), 0, offset, todo=True)
    return Prefiltered(kind, tex, (w, h), len(level_sizes(w, h)) - 1, offset, todo=False)
