"""Reading and writing image files with OpenImageIO, as texgl's linear RGBA float32 (H, W, 4), row 0 = top.

Reading: PNG, JPEG, TIFF, EXR, HDR (anything OpenImageIO opens). 1 channel is grey, 2 grey + alpha,
3 RGB, 4 RGBA; grey is copied to R, G and B, a missing alpha is 1. 8- and 16-bit files hold sRGB-encoded
colour and are decoded to linear, unless the file is tagged linear (oiio:ColorSpace); float files
(EXR, HDR) are linear unless tagged sRGB. Alpha is never encoded. Alpha is returned as stored:
straight (not premultiplied) for PNG and TIFF, OpenImageIO's premultiplying on read being turned off.

Writing, chosen by the file name's extension:
  .png          8-bit sRGB-encoded RGBA
  .jpg .jpeg    8-bit sRGB-encoded RGB (JPEG has no alpha; quality 95)
  .tif .tiff    16-bit sRGB-encoded RGBA (more precision than PNG for gradients, still viewable anywhere)
  .exr          32-bit float linear RGBA (exact)
encode_srgb=False writes linear values instead (for data such as normal maps); only PNG and EXR can
record that, so only they allow it. Values are clamped to [0, 1] in 8- and 16-bit files.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from framework.colour import linear_to_srgb, srgb_to_linear
from framework.errors import TexglError
from framework.textures.limits import size_problem

if TYPE_CHECKING:
    import OpenImageIO as oiio

# extension -> (OpenImageIO pixel format, channels written, sRGB-encoded by default)
WRITE_FORMATS = {
    ".png": ("uint8", 4, True),
    ".jpg": ("uint8", 3, True),
    ".jpeg": ("uint8", 3, True),
    ".tif": ("uint16", 4, True),
    ".tiff": ("uint16", 4, True),
    ".exr": ("float", 4, False),
}
LINEAR_CAPABLE = (".png", ".exr")  # formats whose files keep a "linear" colour-space tag
SRGB_TAG, LINEAR_TAG = "srgb_rec709_scene", "lin_rec709_scene"


@contextmanager
def _native_stderr_kept() -> Iterator[None]:
    """libpng and libjpeg print their complaints straight to file descriptor 2 ("libpng error: IDAT: ..."),
    beside the one message texgl makes of the same error: keep what they print out of the terminal."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with tempfile.TemporaryFile() as sink:
            os.dup2(sink.fileno(), 2)
            try:
                yield
            finally:
                os.dup2(saved, 2)
    finally:
        os.close(saved)


def _first_line(error: str) -> str:
    """OpenImageIO's message for a damaged file is the same failure in up to three lines: the first says it."""
    return error.strip().split("\n")[0]


def read_image(path: str | Path) -> np.ndarray:
    """Read an image file as linear RGBA float32 (H, W, 4); TexglError naming the file if it can't."""
    path = Path(path).resolve()
    if not path.is_file():
        raise TexglError("no such image file" if not path.exists() else "not a file", file=path)
    import OpenImageIO as oiio  # here, not at the top: a grading worker that reads no image file skips its 70 ms

    hints = oiio.ImageSpec()
    hints.attribute("oiio:UnassociatedAlpha", 1)
    with _native_stderr_kept():
        inp = oiio.ImageInput.open(str(path), hints)
        if inp is None:
            raise TexglError(f"cannot read as an image: {_first_line(oiio.geterror()) or 'unknown format'}",
                             file=path)
        try:
            spec = inp.spec()
            _check_size(spec, path)
            pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
            error = inp.geterror()  # a truncated JPEG returns pixels *and* an error
            if pixels is None or error:
                raise TexglError(f"cannot read pixels: {_first_line(error) or 'unknown error'} (a truncated or "
                                 "damaged file)", file=path)
        finally:
            inp.close()
            inp.geterror()  # nothing left pending for OpenImageIO to print when the ImageInput goes

    pixels = np.asarray(pixels, dtype=np.float32).reshape(spec.height, spec.width, spec.nchannels)
    colour = pixels[..., :3] if spec.nchannels >= 3 else np.repeat(pixels[..., :1], 3, axis=2)
    if _is_srgb(spec):
        colour = srgb_to_linear(colour)
    if spec.nchannels in (2, 4):
        alpha = pixels[..., -1:]
    else:
        alpha = np.ones_like(pixels[..., :1])
    return np.concatenate([colour, alpha], axis=2).astype(np.float32)


def write_image(path: str | Path, img: np.ndarray, *, encode_srgb: bool | None = None) -> None:
    """Write a linear RGBA float32 (H, W, 4) image; the format follows the extension (module docstring).

    encode_srgb=None uses the format's default (sRGB for PNG, JPEG, TIFF; linear for EXR).
    Parent folders are created; an existing file is replaced.
    """
    path = Path(path)
    ext = path.suffix.lower()
    if ext not in WRITE_FORMATS:
        raise TexglError(f'cannot write "{ext}" files; allowed: {", ".join(WRITE_FORMATS)}', file=path)
    img = np.asarray(img, dtype=np.float32)
    if img.ndim != 3 or img.shape[2] != 4:
        raise ValueError(f"write_image: expected an (H, W, 4) RGBA image, got shape {img.shape}")
    fmt, channels, default_srgb = WRITE_FORMATS[ext]
    encode = default_srgb if encode_srgb is None else encode_srgb
    if not encode and ext not in LINEAR_CAPABLE:
        raise TexglError(f"a {ext} file cannot record linear values; use .png or .exr", file=path)

    colour = linear_to_srgb(img[..., :3]) if encode else img[..., :3]
    pixels = np.concatenate([colour, img[..., 3:]], axis=2)[..., :channels]
    if fmt != "float":
        pixels = np.clip(pixels, 0.0, 1.0)

    import OpenImageIO as oiio

    spec = oiio.ImageSpec(img.shape[1], img.shape[0], channels, fmt)
    spec.attribute("oiio:ColorSpace", SRGB_TAG if encode else LINEAR_TAG)
    spec.attribute("oiio:UnassociatedAlpha", 1)  # our alpha is straight: don't un-premultiply it
    if ext in (".jpg", ".jpeg"):
        spec.attribute("CompressionQuality", 95)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = oiio.ImageOutput.create(str(path))
    if out is None:
        raise TexglError(f"cannot write image: {oiio.geterror()}", file=path)
    ok = out.open(str(path), spec) and out.write_image(np.ascontiguousarray(pixels))
    error = out.geterror()
    out.close()
    if not ok:
        raise TexglError(f"cannot write image: {error}", file=path)

def _check_size(spec: oiio.ImageSpec, path: Path) -> None:
    """Refuse huge or odd images from the header alone, before any pixel memory is allocated."""
    w, h = spec.width, spec.height
    problem = size_problem(w, h)
    if problem:
        raise TexglError(f"image {problem}", file=path)
    if spec.depth > 1:
        raise TexglError(f"image is a {w}x{h}x{spec.depth} volume; texgl reads 2D images only", file=path)
    if not 1 <= spec.nchannels <= 4:
        raise TexglError(f"image has {spec.nchannels} channels; texgl reads 1 to 4", file=path)


def _is_srgb(spec: oiio.ImageSpec) -> bool:
    """Whether the colour channels are sRGB-encoded: the file's tag if it says, else integer formats are."""
    tag = spec.get_string_attribute("oiio:ColorSpace").lower()
    if "lin" in tag:  # linear, lin_rec709_scene, lin_srgb, scene_linear...
        return False
    if "srgb" in tag:
        return True
    import OpenImageIO as oiio

    return spec.format.basetype not in (oiio.FLOAT, oiio.HALF, oiio.DOUBLE)
