"""Textures: procedural test images and image files, all as linear RGBA float32 (H, W, 4), row 0 = top."""

from framework.textures.image_file import read_image, write_image
from framework.textures.procedural import PROCEDURAL, bricks, checker, generate, uv_grid, zone_plate

__all__ = ["PROCEDURAL", "bricks", "checker", "generate", "read_image", "uv_grid", "write_image", "zone_plate"]
