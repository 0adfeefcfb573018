"""07_solid's hook files for the project's tests: the solution's, GL's own 3D sampler as a peer, and mutated copies."""

from __future__ import annotations

from pathlib import Path

from framework.hooks import SOLUTIONS

SOLUTION = SOLUTIONS / "07_solid" / "solid.glsl"
GL_VOLUME = Path(__file__).parent / "gl_volume.glsl"


def edited(folder: Path, edits: list[tuple[str, str]]) -> Path:
    """A hook folder holding the solution's solid.glsl with `edits` made (each old text must occur once)."""
    text = SOLUTION.read_text()
    for old, new in edits:
        if text.count(old) != 1:
            raise AssertionError(f"solid.glsl: the edit no longer applies ({text.count(old)} matches): {old!r}")
        text = text.replace(old, new)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "solid.glsl").write_text(text)
    return folder
