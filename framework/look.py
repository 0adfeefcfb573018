"""What `texgl view` and `texgl serve` show: a scene rendered with the student's hooks, again whenever the scene,
a texture or a hook file changes (mtimes polled), beside its reference image and their difference ×16 when the
scene is one of the public tests' (`texgl view NAME`, as `texgl render NAME --compare`); and the pixel readout
under the cursor, linear and sRGB-encoded.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from framework.colour import linear_to_srgb
from framework.errors import TexglError

MODES = ("render", "reference", "difference")


@dataclass(frozen=True)
class Target:
    """The scene to render and, for a public test's scene, its reference image (rendered at its size)."""
    scene: Path
    reference: np.ndarray | None = dataclasses.field(default=None, repr=False)  # (H, W, 4) linear float32
    name: str = ""

    @property
    def assignment(self) -> str:
        """The assignment whose scene this is: scenes/ASSIGNMENT/, or an assignment folder's scenes/."""
        from autograder.assignments import of_path

        found = of_path(self.scene)
        return found.name if found is not None else self.scene.resolve().parent.name


def target(argument: str) -> Target:
    """SCENE (a scene file) or NAME (a public test's scene, as `render NAME --compare` takes it)."""
    from autograder.side_by_side import find, scenes_with_references
    from framework.textures.image_file import read_image

    path = Path(argument)
    if path.suffix == ".toml" and not path.is_file():
        raise TexglError(f"scene file not found (resolved to {path.resolve()})", where="SCENE")
    known = scenes_with_references()
    if path.suffix != ".toml" or any(s.resolve() == path.resolve() for s, _ in known.values()):
        try:
            scene, reference = find(argument)
        except TexglError as error:
            detail = error.detail if " is a scene of " in error.detail else (
                f'"{argument}" is neither a scene file (.toml) nor a public test\'s scene (by name: '
                f'{", ".join(k.split("/", 1)[1] for k in known) or "none here"})')
            raise TexglError(detail, where="SCENE") from None
        return Target(scene, read_image(reference), scene.stem)
    return Target(path, None, path.stem)


@dataclass(frozen=True)
class Frame:
    """One render and what goes with it: every image (H, W, 4) linear float32; `error` when it failed."""
    render: np.ndarray | None = dataclasses.field(default=None, repr=False)
    reference: np.ndarray | None = dataclasses.field(default=None, repr=False)
    difference: np.ndarray | None = dataclasses.field(default=None, repr=False)
    measures: str = ""
    error: str = ""

    def image(self, mode: str) -> np.ndarray | None:
        return getattr(self, mode)


def render_frame(target: Target, renderer) -> Frame:
    """The scene rendered now (at the reference's size when it has one), with the grader's difference."""
    from autograder.side_by_side import measure
    from framework.scene import load_scene

    try:
        scene = load_scene(target.scene)
        if target.reference is not None:
            scene = dataclasses.replace(scene, size=(target.reference.shape[1], target.reference.shape[0]))
        pixels = renderer.render(scene).pixels
    except TexglError as error:
        return Frame(reference=target.reference, error=str(error))
    if target.reference is None:
        return Frame(render=pixels)
    difference, measures = measure(pixels, target.reference)
    return Frame(pixels, target.reference, difference, measures)


def watched(scene_path: Path, renderer) -> dict[Path, int]:
    """Files whose change calls for a new frame: the scene, its images and meshes, the hook files it includes."""
    from framework.features import plan_scene
    from framework.scene import load_scene

    files = {scene_path}
    try:
        plan = plan_scene(load_scene(scene_path))
        files |= {Path(t.image) for t in plan.textures if t.image}
        files |= {Path(m.file) for m in plan.meshes if m.file}
        if renderer.resources.hooks:
            files |= {renderer.resources.hooks(h) for p in plan.programs for h in p.hooks}
    except TexglError:
        pass  # a broken scene is shown as an error; the scene file itself is still watched
    return {f: f.stat().st_mtime_ns for f in files if f.exists()}


def srgb8(pixels: np.ndarray) -> np.ndarray:
    """What a PNG of `pixels` holds: sRGB-encoded, 8-bit (the colour clipped to [0, 1] first)."""
    return np.round(linear_to_srgb(np.clip(pixels[..., :3], 0, 1)) * 255).astype(np.uint8)


def pixel_values(pixels: np.ndarray, x: int, y: int) -> dict | None:
    """The pixel at column x, row y (row 0 at the top): linear RGB as rendered, and its 8-bit sRGB encoding."""
    h, w = pixels.shape[:2]
    if not (0 <= x < w and 0 <= y < h):
        return None
    linear = pixels[y, x, :3]
    return {"x": x, "y": y, "linear": [float(v) for v in linear],
            "srgb": [int(v) for v in srgb8(linear.reshape(1, 1, 3)).reshape(3)]}


def readout(pixels: np.ndarray, x: int, y: int) -> str:
    """The pixel's values in one line: '(x, y) linear 0.214 0.214 0.214 · sRGB 128 128 128'."""
    values = pixel_values(pixels, x, y)
    if values is None:
        return ""
    linear = " ".join(f"{v:.4g}" for v in values["linear"])
    return f"({x}, {y}) linear {linear} · sRGB {' '.join(map(str, values['srgb']))}"
