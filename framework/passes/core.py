"""The passes every frame has: the surfaces, drawn from the scene's camera into a float32 target, and the readback
of that target into an `Image`."""

from __future__ import annotations

import numpy as np

from framework.camera import view_projection
from framework.image import Image
from framework.passes import register
from framework.passes.frame import Frame
from framework.plan.types import PassPlan


def colour_target(frame: Frame):
    """The frame's float32 RGBA colour target (with depth), the one readback reads: made once per size."""
    if "colour" not in frame.targets:
        frame.targets["colour"] = frame.resources.framebuffer(frame.size)
    return frame.targets["colour"]


@register("surfaces")
def surfaces(frame: Frame, step: PassPlan) -> None:
    w, h = frame.size
    camera = frame.scene.camera
    frame.draw(frame.plan.draws, colour_target(frame), (0, 0, w, h), view_projection(camera, w / h), camera.eye)


@register("readback")
def readback(frame: Frame, step: PassPlan) -> None:
    w, h = frame.size
    raw = bytearray(w * h * 16)
    colour_target(frame).read_into(raw, components=4, dtype="f4")
    pixels = np.frombuffer(raw, dtype=np.float32).reshape(h, w, 4)[::-1]  # GL's row 0 is the bottom
    frame.targets["image"] = Image(pixels, {})
