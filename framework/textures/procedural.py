"""Procedural test textures: pure numpy, deterministic, linear RGBA float32 (H, W, 4), row 0 = top row.

Each one exists to make a sampling problem visible: hard edges (checker), orientation and seams (uv_grid),
every frequency up to Nyquist at once (zone_plate), a tiling pattern with a period that is not the image
(bricks). Colours are linear RGB in [0,1], like every colour in texgl. Pixel (x, y) is sampled at its
centre; `size` is the width and height in pixels.
"""

from __future__ import annotations

import colorsys
import inspect
import math
from typing import Callable

import numpy as np

from framework.colour import srgb_to_linear
from framework.errors import did_you_mean
from framework.textures.limits import MAX_SQUARE

MAX_SIZE = MAX_SQUARE  # every procedure makes a square texture of size x size pixels


def checker(size: int = 512, squares: int = 8, colour_a=(1.0, 1.0, 1.0), colour_b=(0.0, 0.0, 0.0)) -> np.ndarray:
    """A checkerboard of `squares` x `squares` squares, colour_a in the top-left corner.

    The hardest case for a texture sampler: every edge is a step, so minification shows jaggies,
    moire and shimmering. Squares are exactly size // squares pixels when size % squares == 0.
    """
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("squares", squares, 1, size)
    a, b = _colour_param("colour_a", colour_a), _colour_param("colour_b", colour_b)
    cell = np.arange(size) * squares // size
    odd = (cell[:, None] + cell[None, :]) % 2 == 1
    return _rgba(np.where(odd[..., None], b, a))


def uv_grid(size: int = 1024, cells: int = 8) -> np.ndarray:
    """A labelled UV test grid: cells x cells cells, each with its own colour and a name like "C5".

    The column letter (A, B, ...) counts along u, left to right; the row number (0, 1, ...) counts along v,
    bottom to top. Hue changes per column and brightness per row (row 0 darkest), so a flipped, mirrored,
    rotated or seamed mapping is obvious on a model. Thin dark lines mark each cell's left and top edge,
    so the grid also tiles.

    Row convention: the image is returned top-row-first, like every texgl image, so row "0" (v = 0) is the
    LAST rows of the array: the bottom of the picture as displayed. OpenGL's texture row 0 is t = 0, so the
    texture upload flips the rows; after that, texture coordinate (s, t) = (u, v) lands in cell A0 near (0, 0).
    """
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("cells", cells, 1, 26)
    problem = uv_grid_problem(size, cells)
    if problem:
        raise ValueError(f"uv_grid: {problem}")
    cell_px, scale = size // cells, _label_scale(size, cells)

    colours = np.empty((cells, cells, 3), np.float32)  # [row from the top, column]
    for j in range(cells):
        row = cells - 1 - j
        value = 0.45 + 0.55 * row / max(cells - 1, 1)
        for col in range(cells):
            colours[j, col] = colorsys.hsv_to_rgb(col / cells, 0.75, value)
    colours = srgb_to_linear(colours)

    band = np.arange(size) * cells // size
    img = colours[band[:, None], band[None, :]]
    starts = -(-np.arange(cells) * size // cells)  # first pixel of each cell band
    for j in range(cells):
        for col in range(cells):
            label = _text_mask(f"{chr(ord('A') + col)}{cells - 1 - j}", scale)
            y0 = starts[j] + (cell_px - label.shape[0]) // 2
            x0 = starts[col] + (cell_px - label.shape[1]) // 2
            ink = 0.0 if _luminance(colours[j, col]) > 0.18 else 1.0
            region = img[y0 : y0 + label.shape[0], x0 : x0 + label.shape[1]]
            region[label] = ink

    line = max(1, size // 512)
    on_line = np.arange(size) - starts[band] < line
    img[on_line, :] = 0.02
    img[:, on_line] = 0.02
    return _rgba(img)


def _label_scale(size: int, cells: int) -> int:
    """The font's scale in uv_grid's cells: a label takes 3/10 of a cell's height and 8/10 of its width at most."""
    cell_px = size // cells
    return min(cell_px * 3 // 10 // GLYPH_H, cell_px * 8 // 10 // _text_width(f"Z{cells - 1}"))


def uv_grid_problem(size: int, cells: int) -> str | None:
    """Why uv_grid(size, cells) cannot label its cells (they need 24 px), or None when it can."""
    if _label_scale(size, cells) >= 1:
        return None
    fix = f"use at most {size // 24} cells" if size >= 24 else "a uv_grid needs a size of 24 or more"
    return f"cells of {size // cells} px are too small for labels; {fix}"


def zone_plate(size: int = 512, k: float | None = None) -> np.ndarray:
    """A circular zone plate 0.5 + 0.5 cos(k r^2), grey, values in [0, 1]; r in pixels from the centre.

    Its local frequency grows linearly with r: d(k r^2)/dr / 2pi = k r / pi cycles per pixel. The default
    k = pi / size reaches Nyquist (0.5 cycles per pixel) at r = size / 2, the middle of each edge; the corners,
    beyond Nyquist, already alias in the texture itself. Any resampling error (aliasing, blur, anisotropy)
    shows up as false rings, so one image tests a filter at every frequency and orientation.
    """
    _int_param("size", size, 1, MAX_SIZE)
    if k is None:
        k = math.pi / size
    if isinstance(k, bool) or not isinstance(k, (int, float)) or not math.isfinite(k) or k <= 0:
        raise ValueError(f"zone_plate: k must be a positive number, got {k!r}")
    x = np.arange(size, dtype=np.float64) + 0.5 - size / 2
    r2 = x[:, None] ** 2 + x[None, :] ** 2
    grey = (0.5 + 0.5 * np.cos(k * r2)).astype(np.float32)
    return _rgba(np.repeat(grey[..., None], 3, axis=2))


def bricks(
    size: int = 512,
    rows: int = 8,
    cols: int = 4,
    mortar: float = 0.06,
    brick=(0.55, 0.18, 0.12),
    mortar_colour=(0.8, 0.8, 0.78),
) -> np.ndarray:
    """A running-bond brick wall: `rows` courses of `cols` bricks, every other course shifted by half a brick.

    A periodic pattern with thin features (the mortar joints) that vanish or crawl when minified, and
    whose period is a fraction of the texture. `mortar` is the joint width as a fraction of the brick height;
    each brick has a joint along its top and left edge. It tiles seamlessly when `rows` is even.
    """
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("rows", rows, 1, size)
    _int_param("cols", cols, 1, size)
    if isinstance(mortar, bool) or not isinstance(mortar, (int, float)) or not 0 <= mortar < 1:
        raise ValueError(f"bricks: mortar must be a number in [0, 1), got {mortar!r}")
    brick_c, mortar_c = _colour_param("brick", brick), _colour_param("mortar_colour", mortar_colour)
    course_h, brick_w = size / rows, size / cols
    y = np.arange(size) + 0.5
    x = np.arange(size) + 0.5
    course = np.floor(y / course_h)
    shifted_x = x[None, :] + (course[:, None] % 2) * brick_w / 2
    joint = mortar * course_h
    in_mortar = ((y % course_h) < joint)[:, None] | ((shifted_x % brick_w) < joint)
    return _rgba(np.where(in_mortar[..., None], mortar_c, brick_c))


# mip_debug's level colours, linear RGB, as conformance tests use them (none is the magenta sentinel).
MIP_DEBUG_COLOURS = (
    (1.0, 0.0, 0.0), (1.0, 0.35, 0.0), (1.0, 1.0, 0.0), (0.0, 0.8, 0.0), (0.0, 1.0, 1.0), (0.0, 0.2, 1.0),
    (0.4, 0.0, 0.8), (1.0, 1.0, 1.0), (0.5, 0.5, 0.5), (0.15, 0.15, 0.15), (0.5, 0.25, 0.0), (0.0, 0.35, 0.3),
    (0.6, 0.6, 1.0), (1.0, 0.6, 0.6), (0.6, 1.0, 0.6),
)


def mip_debug_pyramid(size: int = 256) -> list[np.ndarray]:
    """mip_debug's whole pyramid: level k (max(1, size >> k) square) is one solid colour,
    MIP_DEBUG_COLOURS[k]: red, orange, yellow, green, cyan, blue, violet, white, grey, ...
    The framework uploads these levels as they are (instead of averaging level 0), so the level a sampler
    picked shows as its colour, and a blend of two levels as a blend of their colours."""
    _int_param("size", size, 1, MAX_SIZE)
    levels = []
    for k in range(size.bit_length()):
        n = max(1, size >> k)
        colour = np.asarray(MIP_DEBUG_COLOURS[k % len(MIP_DEBUG_COLOURS)], np.float32)
        levels.append(_rgba(np.broadcast_to(colour, (n, n, 3))))
    return levels


def mip_debug(size: int = 256) -> np.ndarray:
    """A mip-level debug texture: level 0 of `mip_debug_pyramid` (solid red); each level its own colour."""
    return mip_debug_pyramid(size)[0]


# --- height fields (04_bump): grey images whose value is the height, in [0, 1]; every one tiles seamlessly. ---

def _grey(height: np.ndarray) -> np.ndarray:
    return _rgba(np.repeat(height.astype(np.float32)[..., None], 3, axis=2))


def _texel_centres(size: int) -> np.ndarray:
    return (np.arange(size, dtype=np.float64) + 0.5) / size


def bumps(size: int = 256, count: int = 8) -> np.ndarray:
    """count × count round bumps, h = sin²(π·count·s)·sin²(π·count·t): smooth, every slope a sine."""
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("count", count, 1, size)
    c = np.sin(np.pi * count * _texel_centres(size)) ** 2
    return _grey(c[:, None] * c[None, :])


def ridges(size: int = 256, count: int = 8) -> np.ndarray:
    """`count` parallel ridges along t (varying with s only), h = |sin(π·count·s)|: sharp valleys, a kink the
    finite differences smear."""
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("count", count, 1, size)
    row = np.abs(np.sin(np.pi * count * _texel_centres(size)))
    return _grey(np.broadcast_to(row[None, :], (size, size)))


def mortar(size: int = 256, rows: int = 8, cols: int = 4, width: float = 0.08) -> np.ndarray:
    """bricks' layout as heights: the bricks at 1, the joints (`width` of a course's height) at 0, with a bevel
    of the same width either side so the slope is finite and the bump has something to show."""
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("rows", rows, 1, size)
    _int_param("cols", cols, 1, size)
    if isinstance(width, bool) or not isinstance(width, (int, float)) or not 0 < width < 0.5:
        raise ValueError(f"mortar: width must be a number in (0, 0.5), got {width!r}")
    t, s = _texel_centres(size) * rows, _texel_centres(size) * cols
    course = np.floor(t)
    along = (s[None, :] + (course[:, None] % 2) * 0.5) % 1.0  # running bond: every other course half a brick on
    across = t % 1.0
    gap_s = width * cols / rows  # the joint's width in units of a brick's length: the same width on the wall
    edge = np.minimum(np.minimum(across, 1 - across)[:, None] / width, np.minimum(along, 1 - along) / gap_s)
    return _grey(np.clip(edge - 1.0, 0.0, 1.0))  # 0 in the joint, a ramp over the bevel, 1 on the brick


def value_noise(size: int = 256, cells: int = 8, octaves: int = 3, seed: int = 1) -> np.ndarray:
    """Tiling value noise: `octaves` layers of smoothly interpolated random values on cells·2^k lattices
    (amplitude halving), rescaled to [0, 1]."""
    _int_param("size", size, 1, MAX_SIZE)
    _int_param("cells", cells, 1, size)
    _int_param("octaves", octaves, 1, 8)
    _int_param("seed", seed, 0, 2**31 - 1)
    problem = noise_problem(size, cells, octaves)
    if problem:
        raise ValueError(f"noise: {problem}")
    rng = np.random.default_rng(seed)
    x = _texel_centres(size)
    total = np.zeros((size, size))
    for k in range(octaves):
        n = cells << k
        lattice = rng.uniform(0, 1, (n, n))
        f = x * n
        i = np.floor(f).astype(int)
        w = f - i
        w = w * w * (3 - 2 * w)  # smoothstep: the slope is continuous across lattice lines
        i0, i1 = i % n, (i + 1) % n  # wraps: the noise tiles
        rows = lattice[i0] * (1 - w)[:, None] + lattice[i1] * w[:, None]
        total += (rows[:, i0] * (1 - w)[None, :] + rows[:, i1] * w[None, :]) * 0.5**k
    span = total.max() - total.min()
    return _grey((total - total.min()) / (span if span > 0 else 1.0))


def noise_problem(size: int, cells: int, octaves: int) -> str | None:
    """Why these noise parameters are refused (its finest lattice, cells·2^(octaves−1), finer than the texels), or None."""
    finest = cells << (octaves - 1)
    return None if finest <= size else f"cells·2^(octaves−1) = {finest} lattice cells exceed the size ({size} texels)"


PROCEDURAL: dict[str, Callable[..., np.ndarray]] = {
    "checker": checker,
    "uv_grid": uv_grid,
    "zone_plate": zone_plate,
    "bricks": bricks,
    "mip_debug": mip_debug,
    "bumps": bumps,
    "ridges": ridges,
    "mortar": mortar,
    "noise": value_noise,
}


def generate(name: str, **params) -> np.ndarray:
    """Make the procedural texture `name` with `params`; ValueError names what is allowed."""
    if name not in PROCEDURAL:
        raise ValueError(f'unknown procedural texture "{name}"{did_you_mean(name, list(PROCEDURAL))}; '
                         f"allowed: {', '.join(PROCEDURAL)}")
    func = PROCEDURAL[name]
    allowed = list(inspect.signature(func).parameters)
    for key in params:
        if key not in allowed:
            raise ValueError(f'{name}: unknown parameter "{key}"{did_you_mean(key, allowed)}; '
                             f"allowed: {', '.join(allowed)}")
    return func(**params)


# A 5x7 bitmap font for the uv_grid labels: each glyph is 7 rows, top first, "#" = ink.
GLYPH_W, GLYPH_H = 5, 7
FONT = {
    "A": ".###./#...#/#...#/#####/#...#/#...#/#...#",
    "B": "####./#...#/#...#/####./#...#/#...#/####.",
    "C": ".###./#...#/#..../#..../#..../#...#/.###.",
    "D": "####./#...#/#...#/#...#/#...#/#...#/####.",
    "E": "#####/#..../#..../####./#..../#..../#####",
    "F": "#####/#..../#..../####./#..../#..../#....",
    "G": ".###./#...#/#..../#.###/#...#/#...#/.####",
    "H": "#...#/#...#/#...#/#####/#...#/#...#/#...#",
    "I": ".###./..#../..#../..#../..#../..#../.###.",
    "J": "..###/...#./...#./...#./...#./#..#./.##..",
    "K": "#...#/#..#./#.#../##.../#.#../#..#./#...#",
    "L": "#..../#..../#..../#..../#..../#..../#####",
    "M": "#...#/##.##/#.#.#/#.#.#/#...#/#...#/#...#",
    "N": "#...#/#...#/##..#/#.#.#/#..##/#...#/#...#",
    "O": ".###./#...#/#...#/#...#/#...#/#...#/.###.",
    "P": "####./#...#/#...#/####./#..../#..../#....",
    "Q": ".###./#...#/#...#/#...#/#.#.#/#..#./.##.#",
    "R": "####./#...#/#...#/####./#.#../#..#./#...#",
    "S": ".####/#..../#..../.###./....#/....#/####.",
    "T": "#####/..#../..#../..#../..#../..#../..#..",
    "U": "#...#/#...#/#...#/#...#/#...#/#...#/.###.",
    "V": "#...#/#...#/#...#/#...#/#...#/.#.#./..#..",
    "W": "#...#/#...#/#...#/#.#.#/#.#.#/#.#.#/.#.#.",
    "X": "#...#/#...#/.#.#./..#../.#.#./#...#/#...#",
    "Y": "#...#/#...#/.#.#./..#../..#../..#../..#..",
    "Z": "#####/....#/...#./..#../.#.../#..../#####",
    "0": ".###./#...#/#..##/#.#.#/##..#/#...#/.###.",
    "1": "..#../.##../..#../..#../..#../..#../.###.",
    "2": ".###./#...#/....#/...#./..#../.#.../#####",
    "3": "#####/...#./..#../...#./....#/#...#/.###.",
    "4": "...#./..##./.#.#./#..#./#####/...#./...#.",
    "5": "#####/#..../####./....#/....#/#...#/.###.",
    "6": "..##./.#.../#..../####./#...#/#...#/.###.",
    "7": "#####/....#/...#./..#../.#.../.#.../.#...",
    "8": ".###./#...#/#...#/.###./#...#/#...#/.###.",
    "9": ".###./#...#/#...#/.####/....#/...#./.##..",
}


def _text_width(text: str) -> int:
    """Width in font pixels of `text`, one blank column between glyphs."""
    return len(text) * (GLYPH_W + 1) - 1


def _text_mask(text: str, scale: int) -> np.ndarray:
    """Boolean ink mask of `text`, each font pixel blown up to scale x scale image pixels with np.kron."""
    mask = np.zeros((GLYPH_H, _text_width(text)), dtype=np.uint8)
    for i, ch in enumerate(text):
        glyph = [[c == "#" for c in row] for row in FONT[ch].split("/")]
        mask[:, i * (GLYPH_W + 1) : i * (GLYPH_W + 1) + GLYPH_W] = glyph
    return np.kron(mask, np.ones((scale, scale), dtype=np.uint8)).astype(bool)


def _luminance(rgb: np.ndarray) -> float:
    """Relative luminance of a linear Rec.709 colour."""
    return float(rgb @ np.array([0.2126, 0.7152, 0.0722], dtype=np.float32))


def _rgba(rgb: np.ndarray) -> np.ndarray:
    """(H, W, 3) -> (H, W, 4) float32 with alpha 1."""
    alpha = np.ones(rgb.shape[:2] + (1,), dtype=np.float32)
    return np.concatenate([rgb.astype(np.float32), alpha], axis=2)


def _int_param(name: str, value, low: int, high: int) -> None:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise ValueError(f"{name} must be a whole number from {low} to {high}, got {value!r}")


def _colour_param(name: str, value) -> np.ndarray:
    try:
        rgb = np.asarray(value, dtype=np.float32)
    except (TypeError, ValueError):
        rgb = None
    if rgb is None or rgb.shape != (3,) or not np.all((rgb >= 0) & (rgb <= 1)):
        raise ValueError(f"{name} must be three linear RGB numbers in [0, 1], got {value!r}")
    return rgb
