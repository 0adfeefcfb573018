"""06_antialiasing, the sample patterns (slides "Sur-échantillonnage", "Perturbations stochastiques"): where in
each pixel the framework shades the scene before the resolve filters the samples into pixels.

Every function returns a float64 array of shape (pixels, count, 2): for each of `pixels` pixels, `count`
positions (x, y) in [0, 1)², the pixel's own square ((0, 0) its lower-left corner, GL's window y up). The
framework shades one pass per sample index (a sub-pixel offset of the whole projection), so a render uses the
first pixel's pattern everywhere; the grader asks for many pixels at once and checks them statistically.
n, count, pixels and seed are integers (numpy 0-d arrays in a render: each hook int()s them first).
`seed` makes a pattern reproducible: the same seed gives the same array (np.random.default_rng(seed)).
"""

from __future__ import annotations

import numpy as np


def regular_pattern(n: int, pixels: int, seed: int) -> np.ndarray:
    """n×n samples at the centres of an n×n grid of strata: ((i + ½)/n, (j + ½)/n), the same in every pixel
    (`seed` is not used: nothing is random). count = n²."""
    n, pixels, seed = int(n), int(pixels), int(seed)  # they may come as numpy 0-d arrays
    # BEGIN SOLUTION
    # TODO: the n×n centres (i + 0.5)/n, (j + 0.5)/n, repeated for every pixel: shape (pixels, n·n, 2).
    c = (np.arange(n) + 0.5) / n
    x, y = np.meshgrid(c, c)
    grid = np.stack([x.ravel(), y.ravel()], axis=-1)
    return np.broadcast_to(grid, (pixels, n * n, 2)).copy()
    # END SOLUTION


def jittered_pattern(n: int, pixels: int, seed: int) -> np.ndarray:
    """One sample per stratum of an n×n grid, uniformly distributed inside its stratum
    [i/n, (i+1)/n) × [j/n, (j+1)/n), independently in every stratum of every pixel. count = n²."""
    n, pixels, seed = int(n), int(pixels), int(seed)  # they may come as numpy 0-d arrays
    # BEGIN SOLUTION
    # TODO: np.random.default_rng(seed); each stratum's corner (i/n, j/n) plus a uniform jitter of
    # TODO: [0, 1/n)² drawn afresh for every stratum of every pixel.
    generator = np.random.default_rng(seed)
    i = np.arange(n)
    x, y = np.meshgrid(i, i)
    corner = np.stack([x.ravel(), y.ravel()], axis=-1).astype(np.float64)
    jitter = generator.random((pixels, n * n, 2))
    return np.minimum((corner + jitter) / n, np.nextafter(1.0, 0.0))  # (n − 1 + u)/n may round to 1
    # END SOLUTION


def random_pattern(count: int, pixels: int, seed: int) -> np.ndarray:
    """`count` samples uniformly distributed over the pixel, independently of each other and of every other
    pixel (no strata)."""
    count, pixels, seed = int(count), int(pixels), int(seed)  # they may come as numpy 0-d arrays
    # BEGIN SOLUTION
    # TODO: rng = np.random.default_rng(seed), then uniform positions in [0, 1)²: shape (pixels, count, 2).
    return np.random.default_rng(seed).random((pixels, count, 2))
    # END SOLUTION
