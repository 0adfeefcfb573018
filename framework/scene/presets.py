"""Scene text shared by the framework, the benchmarks and the tests (TOML, as a scene file holds it), so a camera
or an object that several of them build is written once.

FULL_FRAME_CAMERA: an orthographic camera looking straight down −z at the default plane (2 × 2 at z = 0), which
then fills the frame exactly: pixel (i, j) of an N × N image (row 0 at the top) sees u = (i + 0.5) / N,
v = 1 − (j + 0.5) / N.
"""

from __future__ import annotations

FULL_FRAME_CAMERA = """
[camera]
type = "orthographic"
eye = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
height = 2.0
"""

UNLIT_PLANE = """
[[objects]]
shape = "plane"
[objects.material]
shading = "unlit"
"""


def full_frame(size: tuple[int, int] | None = None, background: tuple[float, float, float] | None = None) -> str:
    """The top-level keys (size, background: the scene's defaults where None), then FULL_FRAME_CAMERA; objects
    follow (UNLIT_PLANE fills the frame)."""
    head = ""
    if size is not None:
        head += f"size = [{int(size[0])}, {int(size[1])}]\n"
    if background is not None:
        head += "background = [" + ", ".join(repr(float(c)) for c in background) + "]\n"
    return head + FULL_FRAME_CAMERA
