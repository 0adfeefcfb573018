"""07_solid's 3D table textures: a volume file read as linear RGBA float32 (D, H, W, 4) in GL's layout ([k][j][i]
is texel (i, j, k); slice k = 0 and row j = 0 at the volume's bottom: p = (0, 0, 0)).

Two kinds of file:
  .npy    a numpy array (D, H, W) of grey or (D, H, W, C) with C = 1 (grey), 3 (RGB) or 4 (RGBA): float values are
          linear; uint8 and uint16 are scaled to [0, 1] (linear too: a volume is data, not a photograph);
  other   an image file of slices read with OpenImageIO (framework.textures.image_file's decoding: sRGB 8- and
          16-bit files are decoded to linear): a multi-page TIFF, one slice per subimage, or a volumetric image
          (depth > 1); each slice top row first, as an image is written.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from framework.errors import TexglError
from framework.colour import srgb_to_linear
from framework.textures.image_file import _is_srgb  # the same rule as 2D images: one place says it

MAX_SIDE = 2048  # GL 4.5's smallest allowed MAX_3D_TEXTURE_SIZE
MAX_TEXELS = 256**3  # 256 MiB as float32 RGBA, as a 2D texture's 4096² (framework/textures/limits.py)


def _size_problem(d: int, h: int, w: int) -> str | None:
    if not all(1 <= n <= MAX_SIDE for n in (d, h, w)):
        return f"is {w}x{h}x{d}; each side must be 1 to {MAX_SIDE} texels"
    if d * h * w > MAX_TEXELS:
        return f"is {w}x{h}x{d} = {d * h * w:,} texels; at most {MAX_TEXELS:,} (256³, 256 MiB as float32 RGBA)"
    return None


def _rgba(values: np.ndarray) -> np.ndarray:
    """(D, H, W, C) → (D, H, W, 4): grey copied to R, G, B; a missing alpha is 1."""
    c = values.shape[3]
    colour = np.repeat(values[..., :1], 3, axis=3) if c < 3 else values[..., :3]
    alpha = values[..., 3:4] if c == 4 else np.ones_like(values[..., :1])
    return np.concatenate([colour, alpha], axis=3).astype(np.float32)


def _read_npy(path: Path) -> np.ndarray:
    with open(path, "rb") as head:
        if head.read(6) != b"\x93NUMPY":  # else np.load takes it for a pickle
            raise TexglError("not a .npy file (numpy.save writes one)", file=path)
    try:
        values = np.load(path, allow_pickle=False)  # a pickle could run code: untrusted input
    except ValueError as error:
        why = ("it holds Python objects (a pickle), which texgl never loads: save a numeric array"
               if "allow_pickle" in str(error) else str(error))
        raise TexglError(f"cannot read as a numpy array: {why}", file=path) from None
    except OSError as error:
        raise TexglError(f"cannot read as a numpy array: {error}", file=path) from None
    if values.ndim == 3:
        values = values[..., None]
    if values.ndim != 4 or values.shape[3] not in (1, 3, 4):
        raise TexglError(f"a volume is (D, H, W) or (D, H, W, C) with C = 1, 3 or 4; this array is {values.shape}",
                         file=path)
    if values.dtype.kind == "u" and values.dtype.itemsize <= 2:
        values = values / float(np.iinfo(values.dtype).max)
    elif values.dtype.kind != "f":
        raise TexglError(f"a volume holds floats, uint8 or uint16; this array is {values.dtype}", file=path)
    problem = _size_problem(*values.shape[:3])
    if problem:
        raise TexglError(f"volume {problem}", file=path)
    values = values.astype(np.float64)
    if not np.isfinite(values).all():
        raise TexglError("the volume holds NaN or infinite values", file=path)
    return _rgba(values)


def _slices(path: Path) -> list[np.ndarray]:
    """Each slice as (H, W, 4) linear, top row first: every subimage, each of them one slice or (a volumetric
    image) several; each size checked from its header before its pixels are read."""
    import OpenImageIO as oiio  # here: only a scene with an image file needs it (a grading worker's start)

    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        raise TexglError(f"cannot read as an image: {oiio.geterror() or 'unknown format'}", file=path)
    count = 1
    while count <= MAX_SIDE and inp.seek_subimage(count, 0):
        count += 1
    inp.close()
    slices: list[np.ndarray] = []
    for k in range(count):
        buf = oiio.ImageBuf(str(path), k, 0)
        spec = buf.spec()
        problem = _size_problem(len(slices) + spec.depth, spec.height, spec.width)
        if problem or not 1 <= spec.nchannels <= 4:
            raise TexglError(f"volume {problem}" if problem else f"slice {k} has {spec.nchannels} channels; "
                             "a volume has 1 to 4", file=path)
        pixels = buf.get_pixels(oiio.FLOAT)
        if pixels is None or buf.has_error:
            raise TexglError(f"cannot read slice {k}: {buf.geterror() or 'unknown error'}", file=path)
        grid = _rgba(np.asarray(pixels, np.float32).reshape(spec.depth, spec.height, spec.width, spec.nchannels))
        if _is_srgb(spec):
            grid[..., :3] = srgb_to_linear(grid[..., :3])
        slices.extend(grid)
    return slices


def read_volume(path: str | Path) -> np.ndarray:
    """The volume file as (D, H, W, 4) float32, GL's layout; TexglError naming the file if it cannot."""
    path = Path(path).resolve()
    if not path.is_file():
        raise TexglError("no such volume file" if not path.exists() else "not a file", file=path)
    if path.suffix.lower() == ".npy":
        return _read_npy(path)
    slices = _slices(path)
    shapes = {s.shape for s in slices}
    if len(shapes) != 1:
        raise TexglError("the slices differ in size: " + ", ".join(f"{w}x{h}" for h, w, _ in sorted(shapes)),
                         file=path)
    problem = _size_problem(len(slices), *slices[0].shape[:2])
    if problem:
        raise TexglError(f"volume {problem}", file=path)
    return np.ascontiguousarray(np.stack([s[::-1] for s in slices]))  # rows bottom first, as GL stores them
