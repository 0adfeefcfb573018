"""Environments read from files, as the six faces' strip (environment_support.glsl's layout: face k in rows
[k·w, (k+1)·w), row 0 of a face its t = 0): six face images, or an equirectangular image resampled into six faces.

Conventions (stated in the README): a face file's top row is its t = 0 row (GL's cube-map upload of an image file
without flipping, as skybox files are made); an equirectangular image has +z (up) at its top row and its columns
run around z from +x (the left edge) towards +y, as 01_mapping's sphere_uv. The resampling is OpenImageIO's own
lat-long lookup (TextureSystem.environment, bilinear at the finest level), on the linear pixels.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from framework.errors import TexglError
from framework.features.environment.cameras import face_rotation
from framework.textures.image_file import read_image, write_image

FACE_KEYS = ("positive_x", "negative_x", "positive_y", "negative_y", "positive_z", "negative_z")


def _read(file: str, where: str) -> np.ndarray:
    try:
        return read_image(Path(file))
    except TexglError as error:  # name the scene's key too
        raise TexglError(error.detail, file=error.file, where=where) from None


def face_strip(files: tuple[str, ...], where: str) -> np.ndarray:
    """(6w, w, 4) float32 from six square face images of one size, in GL's face order."""
    faces = [_read(f, f"{where}.faces.{key}") for key, f in zip(FACE_KEYS, files)]
    w = faces[0].shape[1]
    for key, file, face in zip(FACE_KEYS, files, faces):
        if face.shape[:2] != (w, w):
            raise TexglError(f"a cube face must be square and of the size of positive_x ({w}×{w}); this one is "
                             f"{face.shape[1]}×{face.shape[0]}", file=Path(file), where=f"{where}.faces.{key}")
    return np.concatenate(faces).astype(np.float32)


def face_directions(face: int, size: int) -> np.ndarray:
    """(size, size, 3) the world direction through each texel centre of face `face` (row 0 = t = 0): the face's
    camera (cameras.py) looks through (x, y, −1) in view space, x = 2s − 1, y = 2t − 1."""
    c = (np.arange(size) + 0.5) / size * 2.0 - 1.0
    x, y = np.meshgrid(c, c)
    view = np.stack([x, y, -np.ones_like(x)], axis=-1)
    return view @ face_rotation(face)  # rotᵀ · v for each v: view → world


def equirectangular_strip(file: str, size: int, where: str) -> np.ndarray:
    """(6·size, size, 4) float32: the equirectangular image `file` seen through each face's texel centres."""
    import OpenImageIO as oiio  # here: only a scene with an image file needs it (a grading worker's start)

    pixels = _read(file, f"{where}.environment")  # linear RGBA, checked (size, format); sRGB files decoded
    with tempfile.TemporaryDirectory(prefix="texgl-env-") as tmp:
        linear = Path(tmp) / "latlong.exr"
        write_image(linear, pixels)
        name, system = str(linear), oiio.TextureSystem(shared=False)
        try:
            option = oiio.TextureOpt()
            zero = (0.0, 0.0, 0.0)
            faces = []
            for face in range(6):
                d = face_directions(face, size).reshape(-1, 3)
                # OpenImageIO's lat-long maps have +y up and u = 0 at −z, ¼ at +x: (d_y, d_z, −d_x) puts our +z
                # at the top and our +x at u = 0, +y at u = ¼.
                looked = [system.environment(name, option, (y, z, -x), zero, zero, 4) for x, y, z in d]
                faces.append(np.asarray(looked, dtype=np.float32).reshape(size, size, 4))
        finally:
            oiio.TextureSystem.destroy(system)
    return np.concatenate(faces)
