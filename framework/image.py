"""`Image`: what a render produces. Linear float32 RGBA, top row first, with the metadata that made it."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from framework.textures.image_file import read_image, write_image


@dataclass(frozen=True)
class Image:
    pixels: np.ndarray  # (H, W, 4) float32, linear RGB, row 0 at the top
    metadata: dict = field(default_factory=dict)

    @property
    def size(self) -> tuple[int, int]:
        return self.pixels.shape[1], self.pixels.shape[0]

    def save(self, path: str | Path) -> Path:
        """PNG and JPEG are written sRGB-encoded 8-bit, EXR as linear float (OpenImageIO)."""
        path = Path(path)
        write_image(path, self.pixels)
        return path

    @classmethod
    def load(cls, path: str | Path) -> "Image":
        return cls(read_image(Path(path)), {"source": str(path)})
