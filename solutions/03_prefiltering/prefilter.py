"""03_prefiltering, the precomputation ("précalcul", slide "Préfiltrage"): the mip pyramid, the RIP map and the
summed-area table ("table de sommation"), built on the CPU with numpy; the framework uploads what they return.

Every image here is (H, W, 4) float32, LINEAR RGB(A) (never sRGB-encoded values: averaging encoded values
darkens), in GL's layout: row 0 is t = 0 (the bottom of the picture), column 0 is s = 0.
"""

from __future__ import annotations

import numpy as np


def halve_axis(a: np.ndarray, axis: int) -> np.ndarray:
    """Halve one axis of `a` with an exact box filter: n texels → m = max(1, ⌊n/2⌋) texels.

    Child texel i covers the parent's interval [i·n/m, (i+1)·n/m] (2 parent texels when n is even, 2.5 when
    n is odd, 1 when n is 1): its value is the parent's average over that interval, each parent texel
    weighted by the length of its overlap. So no texel is dropped, and the average of the whole image is
    kept exactly (up to rounding). For even n this is the plain 2-tap box, (a + b)/2.
    """
    # BEGIN SOLUTION
    # TODO: m = max(1, n // 2); for each child i, the parent texels p that overlap [i·n/m, (i+1)·n/m],
    # TODO: weighted by their overlap / (n/m). Even n: the mean of each pair. Compute in float64.
    a = np.asarray(a, dtype=np.float64)
    n = a.shape[axis]
    m = max(1, n // 2)
    if n == 2 * m:  # even: the mean of each pair
        shape = a.shape[:axis] + (m, 2) + a.shape[axis + 1:]
        return a.reshape(shape).mean(axis=axis + 1)
    # Odd (or 1): in units of 1/m parent texels the child i covers [i·n, (i+1)·n] and parent p covers
    # [p·m, (p+1)·m], so the overlaps are exact integers; a child spans at most 3 parents (n/m < 3).
    i = np.arange(m)
    out = 0.0
    for tap in range(3):
        p = (i * n) // m + tap
        lo = np.maximum(p * m, i * n)
        hi = np.minimum((p + 1) * m, (i + 1) * n)
        w = np.maximum(hi - lo, 0) / n  # overlap / (n/m), in units of 1/m: divide by n
        p = np.minimum(p, n - 1)
        shape = [1] * a.ndim
        shape[axis] = m
        out = out + np.take(a, p, axis=axis) * w.reshape(shape)
    return out
    # END SOLUTION


def build_mip_pyramid(image: np.ndarray) -> list[np.ndarray]:
    """The mip pyramid ("MIP mapping"): [level 0 = image, level 1, ..., the 1×1 level], float32.

    Level k+1 halves both axes of level k (`halve_axis`): max(1, ⌊w/2⌋) × max(1, ⌊h/2⌋), the sizes GL gives
    a mip pyramid, until 1×1. For 2^n × 2^n the levels hold 4/3 of the image's texels in all.
    """
    # BEGIN SOLUTION
    # TODO: start from the image (float32); halve both axes until the level is 1×1.
    levels = [np.ascontiguousarray(image, dtype=np.float32)]
    while levels[-1].shape[0] > 1 or levels[-1].shape[1] > 1:
        levels.append(halve_axis(halve_axis(levels[-1], 1), 0).astype(np.float32))
    return levels
    # END SOLUTION


def build_rip_map(image: np.ndarray) -> list[list[np.ndarray]]:
    """The RIP map (Haines-Möller): rip[j][i] is the image with u (the width) halved i times and v (the height)
    halved j times, by the same box filter; i up to ⌊log2 w⌋, j up to ⌊log2 h⌋. rip[k][k] is mip level k.
    """
    # BEGIN SOLUTION
    # TODO: the first row of the table halves u only; each next row halves v of the row above.
    row = [np.asarray(image, dtype=np.float64)]
    while row[-1].shape[1] > 1:
        row.append(halve_axis(row[-1], 1))
    rip = [row]
    while rip[-1][0].shape[0] > 1:
        rip.append([halve_axis(level, 0) for level in rip[-1]])
    return [[level.astype(np.float32) for level in row] for row in rip]
    # END SOLUTION


def build_sat(image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The summed-area table ("table de sommation"), exact: 64-bit integers, and its scale.

    Each texel is quantised to an integer, q = round(image · scale) (per channel), and
        table[y, x] = Σ over texels x' < x, y' < y of q[y', x']      (modulo 2⁶⁴, two's complement)
    shape (H+1, W+1, 4) np.uint64, with a zero first row and column, so the sum over texels [x0, x1) × [y0, y1) is
        table[y1, x1] − table[y0, x1] − table[y1, x0] + table[y0, x0]      (64-bit integer arithmetic, exact)
    and the box's average is that sum / ((x1 − x0)(y1 − y0)) / scale. The GL device gets the table as two
    RGBA32UI textures, its low and high 32-bit words; sat_box redoes the 64-bit arithmetic with carries.

    Why: a float32 table (24-bit mantissa) holds sums that grow to W·H·mean far from the origin (8·10⁶ for
    4096² of 0.5, where a float32's step is 0.5); a small box's sum is the difference of such nearly equal
    numbers, off by up to 0.5. Subtracting the mean first only helps where the local mean stays near the global
    one (noise); on a ramp the sums drift again. Integers have no rounding at all: the sums wrap around modulo
    2⁶⁴ far from the origin, and the wrap cancels in the difference, which is exact whenever the box's own sum
    fits in a signed 64-bit integer: so scale is chosen to make every box sum fit, |Σ q| ≤ W·H·max|q| ≤ 2⁶².

    scale: (4,) float32, powers of two: 2^e with e = 62 − ⌈log2(W·H)⌉ − k, where max|image| < 2^k, clamped to
    [−126, 126] (a float32's normal range). The only error left is the quantisation, at most ½·2^−e per texel
    (≤ max|image|·W·H·2⁻⁶¹: 7·10⁻¹² for 4096² in [0, 1]), then float32's rounding of the average on the device.
    """
    # BEGIN SOLUTION
    # TODO: per channel: the largest |value| (max|v| < 2^k, np.frexp gives k), e = 62 − ⌈log2(W·H)⌉ − k (clamp to
    # TODO: [−126, 126]), q = np.rint(v · 2^e) as np.int64; cumulative sums along both axes in np.uint64 (view the
    # TODO: int64 as uint64: numpy wraps uint64 around modulo 2⁶⁴, which is what we want); a zero row and column.
    image = np.asarray(image)
    h, w, c = image.shape
    biggest = np.abs(image).max(axis=(0, 1)).astype(np.float64)
    k = np.frexp(biggest)[1]  # biggest = f·2^k, ½ ≤ f < 1 (0 for a black channel)
    bits = int(h * w - 1).bit_length()  # W·H ≤ 2^bits
    e = np.clip(62 - bits - k, -126, 126)
    scale = np.ldexp(1.0, e)
    table = np.zeros((h + 1, w + 1, c), dtype=np.uint64)
    for ch in range(c):  # one channel at a time keeps memory low
        q = np.rint(image[..., ch].astype(np.float64) * scale[ch]).astype(np.int64).view(np.uint64)
        np.cumsum(q, axis=0, out=q)
        np.cumsum(q, axis=1, out=q)
        table[1:, 1:, ch] = q
        del q
    return table, scale.astype(np.float32)
    # END SOLUTION
