"""04_bump, the precomputation ("précalcul des deux dérivées partielles", slide "Bump map"): the height image's
two partial derivatives, computed once on the CPU with numpy; the framework uploads them as a texture that the
fragment stage samples (filtered like the heights) instead of differencing the heights on the fly.

height: (H, W) float32, the height image's values (row 0 is t = 0, GL's layout; column 0 is s = 0).
"""

from __future__ import annotations

import numpy as np

WRAP_REPEAT, WRAP_CLAMP = 0, 1  # the `wrap` argument, as the scene's wrap key names them (GL's REPEAT, CLAMP_TO_EDGE)


def height_gradients(height: np.ndarray, scale: float, wrap: int) -> np.ndarray:
    """(H, W, 2) float32: (∂d/∂s, ∂d/∂t) at each texel centre, for the height d = scale · height.

    Central differences over the two neighbours: texel centres are 1/W apart in s and 1/H in t, so
        ∂d/∂s ≈ scale · (h[i, j+1] − h[i, j−1]) · W/2,      ∂d/∂t ≈ scale · (h[i+1, j] − h[i−1, j]) · H/2.
    Beyond the border the neighbour follows `wrap`, as the sampler does: WRAP_REPEAT takes the other side's texel,
    WRAP_CLAMP the edge texel itself (so the edge gets a one-sided difference, halved). 1×N and N×1 images have zero
    slope along their single texel.
    """
    # BEGIN SOLUTION
    # TODO: the neighbours j+1 and j−1 along each axis (np.roll for repeat, clamped indices for clamp);
    # TODO: their difference times W/2 (H/2) and the scale; stack (d/ds, d/dt) on the last axis.
    h = np.asarray(height, dtype=np.float64)
    slopes = []
    for axis in (1, 0):  # s runs along a row (axis 1), t along a column (axis 0)
        n = h.shape[axis]
        if int(wrap) == WRAP_REPEAT:
            ahead, behind = np.roll(h, -1, axis=axis), np.roll(h, 1, axis=axis)
        else:
            i = np.arange(n)
            ahead = np.take(h, np.minimum(i + 1, n - 1), axis=axis)
            behind = np.take(h, np.maximum(i - 1, 0), axis=axis)
        slopes.append((ahead - behind) * (n / 2.0) * float(scale))
    return np.stack(slopes, axis=-1).astype(np.float32)
    # END SOLUTION
