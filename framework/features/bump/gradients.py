"""The `precomputed` derivatives: the student's numpy hook height_gradients on the height image, once per image,
scale, wrap mode and hook file version, checked, uploaded as an RGBA32F texture (∂d/∂s, ∂d/∂t, 0, 0) that the
fragment stage samples with the heights' sampler. A stub (NotImplementedError) uploads a 1×1 placeholder flagged
`todo`: the bumped fragments render magenta."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from framework.errors import TexglError
from framework.hooks import NotImplementedHook
from framework.hookspec import WRAP_MODES
from framework.plan.types import TexturePlan

GRADIENT_HOOKS = "04_bump/bump.py"


@dataclass
class Gradients:
    texture: moderngl.Texture
    todo: bool  # height_gradients is a stub


def heights(pixels: np.ndarray) -> np.ndarray:
    """The height image the hook gets: the red channel, linear float32, in GL's layout (row 0 = t = 0)."""
    return np.ascontiguousarray(pixels[::-1, :, 0], dtype=np.float32)


def checked(result: object, shape: tuple[int, int], file: str, where: str) -> np.ndarray:
    """The hook's result as (H, W, 2) float32, or a TexglError naming the hook file, the scene's key and what was
    expected."""
    array = np.asarray(result) if isinstance(result, np.ndarray) else None
    if array is None or array.shape != (*shape, 2) or array.dtype.kind not in "fiu":
        got = f"{type(result).__name__} {getattr(result, 'shape', '')}".strip()
        raise TexglError(f"height_gradients returned {got} for the heights of {where}; expected an array of shape "
                         f"{(*shape, 2)} (∂d/∂s, ∂d/∂t per texel)", file=file)
    if not np.isfinite(array).all():
        raise TexglError(f"height_gradients returned NaN or infinite values for the heights of {where}", file=file)
    return array.astype(np.float32)


def gradient_texture(resources, plan: TexturePlan, scale: float) -> Gradients:
    pixels = resources.pixels(plan)
    h = heights(pixels)
    version = resources.hook_version(GRADIENT_HOOKS)
    key = ("height_gradients", resources.content_digest(pixels), float(scale), plan.wrap, version)

    def make() -> Gradients:
        try:
            result = resources.run_python_hook(GRADIENT_HOOKS, "height_gradients", h, np.float32(scale),
                                               np.int32(WRAP_MODES[plan.wrap]))
        except NotImplementedHook:
            return Gradients(resources.gl.texture((1, 1), 4, np.zeros(4, np.float32).tobytes(), dtype="f4"), True)
        slopes = checked(result, h.shape, version[0], plan.where)
        rgba = np.zeros((*h.shape, 4), np.float32)
        rgba[..., :2] = slopes
        return Gradients(resources.gl.texture((h.shape[1], h.shape[0]), 4, rgba.tobytes(), dtype="f4"), False)

    return resources.cached(key, make)
