"""How large a texture may be, from a file or a procedure: texgl keeps every texture as float32 RGBA."""

from __future__ import annotations

import math

# GL 4.5's smallest allowed MAX_TEXTURE_SIZE: every conforming driver (llvmpipe's is 16384) takes this side.
MAX_SIDE = 16384
# 4096² texels: 256 MiB as float32 RGBA, 341 MiB with its mip pyramid, within a Gradescope grader's 768 MB;
# GL's own side limit would allow 16384² = 4 GiB.
MAX_PIXELS = 4096 * 4096
MAX_SQUARE = math.isqrt(MAX_PIXELS)  # the largest square texture


def size_problem(width: int, height: int) -> str | None:
    """Why a width × height texture is refused, or None when it is allowed."""
    if not (1 <= width <= MAX_SIDE and 1 <= height <= MAX_SIDE):
        return f"is {width}x{height}; each side must be 1 to {MAX_SIDE} pixels"
    if width * height > MAX_PIXELS:
        return (f"is {width}x{height} = {width * height:,} pixels; at most {MAX_PIXELS:,} "
                f"({MAX_SQUARE}x{MAX_SQUARE}, {MAX_PIXELS * 16 >> 20} MiB as float32 RGBA)")
    return None
