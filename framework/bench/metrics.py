"""Error of a render against its ground truth: RMS and max over linear RGB, and FLIP's mean (OpenImageIO ≥ 3.1's
`FLIP_diff`, LDR: both images clipped to [0, 1]) where this OpenImageIO has it, else None."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import OpenImageIO as oiio


@dataclass(frozen=True)
class Error:
    rms: float
    max: float
    flip: float | None


def _buf(rgb: np.ndarray) -> oiio.ImageBuf:
    return oiio.ImageBuf(np.ascontiguousarray(np.clip(rgb, 0.0, 1.0), dtype=np.float32))


def flip_mean(test: np.ndarray, reference: np.ndarray) -> float | None:
    if not hasattr(oiio.ImageBufAlgo, "FLIP_diff"):
        return None
    flip = oiio.ImageBufAlgo.FLIP_diff(_buf(reference), _buf(test), hdr=0)
    return None if flip.has_error else float(flip.spec().get_float_attribute("FLIP:meanerror", 0.0))


def error(test: np.ndarray, truth: np.ndarray) -> Error:
    diff = test.astype(np.float64) - truth
    return Error(rms=float(np.sqrt(np.mean(diff ** 2))), max=float(np.abs(diff).max()), flip=flip_mean(test, truth))
