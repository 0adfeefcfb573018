"""sRGB <-> linear conversion (IEC 61966-2-1, the exact piecewise curve, not a 2.2 gamma).

Textures are filtered, blended and lit in linear light; 8-bit files store sRGB-encoded values.
Both functions take any array shape, clamp negatives to 0 and return float32.
"""

from __future__ import annotations

import numpy as np


def srgb_to_linear(a: np.ndarray) -> np.ndarray:
    """Decode sRGB-encoded values in [0,1] to linear light (the sRGB EOTF)."""
    a = np.maximum(np.asarray(a, dtype=np.float32), 0.0)
    return np.where(a <= 0.04045, a / 12.92, ((a + 0.055) / 1.055) ** 2.4).astype(np.float32)


def linear_to_srgb(a: np.ndarray) -> np.ndarray:
    """Encode linear light values in [0,1] as sRGB (the inverse of srgb_to_linear)."""
    a = np.maximum(np.asarray(a, dtype=np.float32), 0.0)
    return np.where(a <= 0.0031308, a * 12.92, 1.055 * a ** (1 / 2.4) - 0.055).astype(np.float32)
