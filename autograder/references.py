"""Reference images and probe values, from `solutions/`, in each assignment folder's `references/`
(autograder/assignments/<topic>/).

`texgl references [ASSIGNMENT]` writes, for each scene in the folder's `scenes/`, `<scene>.exr`
(linear float, 128²), `probes.npz` (each hook of the solution on the grids of the folder's `grids.py`: the
inputs and the values, a record of what the solution computes, for comparisons without solutions/) and
`manifest.json`: the blake2b digest of every source the references are made from (`sources`).

`check` asks two questions. Stale: did a source change since the references were written (a digest
differs)? Current: does a fresh render, and the solution on the recorded inputs, give the recorded pixels
and values, within `TOLERANCE`? Bit for bit is the wrong question across machines: llvmpipe's machine code
depends on the CPU and the Mesa build (facts.md), and the references are committed from one machine.
"""

from __future__ import annotations

import dataclasses

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from autograder import assignments as folders
from autograder import recording
from autograder.plugin import DEFAULT_SIZE
from autograder.sandbox import Sandbox
from framework.hooks import ROOT, SOLUTIONS
from framework.scene import Scene, load_scene

FORMAT = 2  # manifest.json's layout; a manifest of another format is reported, not read

# The framework code that decides what a scene renders to and what a probe returns: the renderer and its plan,
# the GL resources (meshes, textures, pyramids), the geometry, the textures (procedural and files), the camera,
# colour conversions, the image type, the prober, how hooks are bound (hooks.py, hookspec.py), and the shaders
# (compose.py and every piece in glsl/). Left out on purpose: framework/scene/, because each scene is digested
# as the framework reads it (every field, defaults included), so a changed default or unit counts and a
# reworded error message does not; platforms/ (EGL and OSMesa render bit-identically, facts.md); oracles/ (they
# judge, they do not render); the command line, viewer, bench, handout, packaging and errors; the autograder's
# sandbox, worker and protocol, which move arrays without computing them. The probe inputs
# (the grids.py of the folder) need no digest: the recorded inputs themselves are compared with today's grids. A
# change these digests miss still shows, on the machine that makes it, as pixels beyond the tolerance.
RENDER_CODE = (
    "framework/renderer.py", "framework/plan", "framework/features", "framework/passes", "framework/camera.py",
    "framework/colour.py",
    "framework/image.py", "framework/probe.py", "framework/hooks.py", "framework/hookspec.py",
    "framework/gpu", "framework/geometry", "framework/textures", "framework/shaders",
)
CODE_SUFFIXES = (".py", ".glsl")


@dataclass(frozen=True)
class Tolerance:
    """|fresh − recorded| ≤ ulps · eps · max(1, |recorded|), eps = 2⁻²³ (float32's ulp at 1.0).

    Why this form and size: the committed references (Mesa 22.3.6-1+deb12u1, on another CPU) and this
    project's renders on an AVX-512 machine with deb12u2 differ by up to 1.19e-7 on [0, 1] values: one eps, that
    is 1 ulp just above 1.0 and 2 just below. Such differences come from how llvmpipe orders and fuses float32
    operations on intermediates of order 1 (vector width, FMA, rcp/rsqrt refinement), so they grow with the value
    (the relative part) but do not shrink with it below the ulp of those intermediates (the absolute part, at
    1.0). 4 eps (4.8e-7) is four times what was measured; a real change (a formula, a texel, a scene value) moves
    some pixel by far more, and the tests show a single value off by 1e-5 reported. NaN matches NaN, ±inf only
    itself.
    """

    ulps: float = 4.0

    def bound(self, recorded: np.ndarray) -> np.ndarray:
        return self.ulps * float(np.finfo(np.float32).eps) * np.maximum(1.0, np.abs(recorded))

    def differences(self, recorded: np.ndarray, fresh: np.ndarray) -> str | None:
        """None when `fresh` matches `recorded`; else how many values differ beyond the bound, and by how much."""
        recorded, fresh = np.asarray(recorded), np.asarray(fresh)
        if recorded.shape != fresh.shape:
            return f"shape {fresh.shape}, recorded {recorded.shape}"
        r, f = recorded.astype(np.float64), fresh.astype(np.float64)
        same = (r == f) | (np.isnan(r) & np.isnan(f))
        with np.errstate(invalid="ignore"):
            error = np.abs(f - r)
            beyond = ~same & ~(np.isfinite(r) & np.isfinite(f) & (error <= self.bound(r)))
        if not beyond.any():
            return None
        worst = np.max(error[beyond])  # NaN when a NaN appeared or vanished
        return (f"{int(beyond.sum())} of {beyond.size} values differ by more than {self.ulps:g} float32 ulps "
                f"(max {worst:.3g})")


TOLERANCE = Tolerance()


def _digest(data: bytes) -> str:
    return hashlib.blake2b(data, digest_size=16).hexdigest()


def assignments() -> list[str]:
    return folders.names()


def _scenes(assignment: str, root: Path = ROOT) -> list[Path]:
    return sorted((root / folders.get(assignment).relative / "scenes").glob("*.toml"))


def _scene_digest(scene: Scene, root: Path) -> str:
    """The scene as the framework reads it: its dataclasses' repr, with the paths relative to root."""
    return _digest(repr(scene).replace(str(root.resolve()), "").encode())


def _scene_files(scene: object) -> list[Path]:
    """The files a scene reads, wherever its tables name one: texture images, OBJ models, environments…
    (procedural textures are code: RENDER_CODE)."""
    if isinstance(scene, Path):
        return [scene]
    if isinstance(scene, (tuple, list)):
        return [p for item in scene for p in _scene_files(item)]
    if dataclasses.is_dataclass(scene):
        return [p for f in dataclasses.fields(scene) if f.name != "path" for p in _scene_files(getattr(scene, f.name))]
    return []


def _key(path: Path, root: Path) -> str:
    path = path.resolve()
    return path.relative_to(root.resolve()).as_posix() if path.is_relative_to(root.resolve()) else str(path)


def sources(assignment: str, root: Path = ROOT) -> dict[str, str]:
    """path → digest of what the references are made from: the assignment's autograder scenes (as read), the
    files they read, the solution's hook files, the folder's hook table (assignment.toml) and RENDER_CODE.
    `root` is the repository (or a copy of it)."""
    scenes = {path: load_scene(path) for path in _scenes(assignment, root)}
    files = {f for scene in scenes.values() for f in _scene_files(scene)}
    files |= {p for p in (root / "solutions" / assignment).iterdir() if p.is_file() and p.suffix in CODE_SUFFIXES}
    files |= {root / folders.get(assignment).relative / "assignment.toml"}  # how its hooks are probed
    for rel in RENDER_CODE:
        path = root / rel
        files |= {path} if path.is_file() else {p for p in path.rglob("*") if p.suffix in CODE_SUFFIXES}
    digests = {_key(p, root): _digest(p.read_bytes()) for p in files}
    digests |= {_key(path, root): _scene_digest(scene, root) for path, scene in scenes.items()}
    return dict(sorted(digests.items()))


def stale(recorded: dict[str, str], current: dict[str, str]) -> list[str]:
    """The sources that changed, appeared or disappeared between two `sources()` digests."""
    changed = [f"{k} changed" for k in sorted(recorded.keys() & current.keys()) if recorded[k] != current[k]]
    return (changed + [f"{k} is new" for k in sorted(current.keys() - recorded.keys())]
            + [f"{k} is gone" for k in sorted(recorded.keys() - current.keys())])


def render_all(assignment: str, sandbox: Sandbox) -> dict[str, np.ndarray]:
    sandbox.load(SOLUTIONS / assignment)
    return {p.stem: sandbox.render(p, DEFAULT_SIZE) for p in _scenes(assignment)}


def probe_sets(assignment: str) -> dict[str, tuple[list[np.ndarray], np.ndarray | None]]:
    """hook → (args, texture): the inputs recorded in probes.npz, from the assignment folder's
    `grids.probe_sets()` (none where it has none)."""
    grids = folders.get(assignment).module("grids")
    return grids.probe_sets() if grids is not None and hasattr(grids, "probe_sets") else {}


def _inputs(hook: str, args: list[np.ndarray], texture: np.ndarray | None) -> dict[str, np.ndarray]:
    """probes.npz's names for one hook's inputs: `<hook>.arg<k>`, `<hook>.texture`."""
    out = {f"{hook}.arg{k}": np.asarray(a, np.float32) for k, a in enumerate(args)}
    return out if texture is None else {**out, f"{hook}.texture": texture}


def _recorded_inputs(hook: str, recorded: dict[str, np.ndarray]) -> tuple[list[np.ndarray], np.ndarray | None]:
    args = [recorded[f"{hook}.arg{k}"] for k in range(sum(n.startswith(f"{hook}.arg") for n in recorded))]
    return args, recorded.get(f"{hook}.texture")


def probe_all(assignment: str, sandbox: Sandbox) -> dict[str, np.ndarray]:
    sandbox.load(SOLUTIONS / assignment)
    out = {}
    for hook, (args, texture) in probe_sets(assignment).items():
        out |= _inputs(hook, args, texture)
        out[f"{hook}.values"] = sandbox.probe(hook, args, texture=texture).values
    return out


def manifest(assignment: str, images: list[str], hooks: list[str]) -> dict:
    return {"format": FORMAT, "size": list(DEFAULT_SIZE), "images": sorted(images), "probes": sorted(hooks),
            "sources": sources(assignment)}


def write(assignment: str, sandbox: Sandbox, folder: Path | None = None) -> list[Path]:
    from framework.textures.image_file import write_image

    folder = folder or folders.get(assignment).references
    folder.mkdir(parents=True, exist_ok=True)
    images = render_all(assignment, sandbox)
    written = []
    for name, pixels in images.items():
        write_image(folder / f"{name}.exr", pixels)
        written.append(folder / f"{name}.exr")
    recording.record(assignment, folder, SOLUTIONS / assignment)
    written += [folder / recording.NPZ, folder / recording.INDEX]
    for old in folder.glob("*.exr"):
        if old.stem not in images:
            old.unlink()
    np.savez_compressed(folder / "probes.npz", **probe_all(assignment, sandbox))
    written.append(folder / "probes.npz")
    record = manifest(assignment, [f"{name}.exr" for name in images], list(probe_sets(assignment)))
    (folder / "manifest.json").write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    return written


def check(assignment: str, sandbox: Sandbox, folder: Path | None = None) -> list[str]:
    """Problems with the references in `folder` (the committed ones by default); empty when they are current."""
    folder = folder or folders.get(assignment).references
    manifest_file = folder / "manifest.json"
    if not manifest_file.is_file():
        return [f"{assignment}: no manifest: run `texgl references {assignment}`"]
    recorded = json.loads(manifest_file.read_text())
    if recorded.get("format") != FORMAT:
        return [f"{manifest_file}: written by another version of `texgl references` (format "
                f"{recorded.get('format', 1)}, this one reads {FORMAT}): run `texgl references {assignment}`"]
    return [*_check_sources(assignment, recorded, folder), *_check_images(assignment, sandbox, recorded, folder),
            *_check_probes(assignment, sandbox, recorded, folder),
            *recording.check(assignment, SOLUTIONS / assignment)]


def _check_sources(assignment: str, recorded: dict, folder: Path) -> list[str]:
    changes = stale(recorded["sources"], sources(assignment))
    if recorded["size"] != list(DEFAULT_SIZE):
        changes.append(f"the size is {DEFAULT_SIZE}, not {tuple(recorded['size'])}")
    return [f"{folder}: stale, made before {', '.join(changes)}: run `texgl references {assignment}`"] if changes else []


def _check_images(assignment: str, sandbox: Sandbox, recorded: dict, folder: Path) -> list[str]:
    from framework.textures.image_file import read_image

    fresh = render_all(assignment, sandbox)
    problems = [f"{folder / name}: recorded, but no scene renders it any more"
                for name in sorted(set(recorded["images"]) - {f"{n}.exr" for n in fresh})]
    for name, pixels in fresh.items():
        path = folder / f"{name}.exr"
        if not path.is_file():
            problems.append(f"{path}: missing: run `texgl references {assignment}`")
            continue
        difference = TOLERANCE.differences(read_image(path), pixels)
        if difference:
            problems.append(f"{path}: differs from a fresh render: {difference}")
    return problems


def _check_probes(assignment: str, sandbox: Sandbox, recorded: dict, folder: Path) -> list[str]:
    """The recorded inputs against today's grids, and the solution on the recorded inputs against the recorded
    values (on the recorded inputs, so that an input a float32 ulp off on this machine, at a seam, cannot flip
    the value compared)."""
    path = folder / "probes.npz"
    if not path.is_file():
        return [f"{path}: missing"]
    with np.load(path, allow_pickle=False) as npz:
        values = {k: npz[k] for k in npz.files}
    sandbox.load(SOLUTIONS / assignment)
    problems = []
    for hook, (args, texture) in probe_sets(assignment).items():
        if f"{hook}.values" not in values:
            problems.append(f"{path}: no values for {hook}")
            continue
        got_args, got_texture = _recorded_inputs(hook, values)
        for name, today in _inputs(hook, args, texture).items():
            difference = TOLERANCE.differences(values[name], today) if name in values else "missing"
            if difference:
                problems.append(f"{path}: {name}, the recorded input, is not what the assignment's grids.py builds now: {difference}")
        if len(got_args) == len(args):
            fresh = sandbox.probe(hook, got_args, texture=got_texture).values
            difference = TOLERANCE.differences(values[f"{hook}.values"], fresh)
            if difference:
                problems.append(f"{path}: {hook}.values, the solution's, differ from the recorded ones: {difference}")
    extra = sorted(set(recorded["probes"]) - set(probe_sets(assignment)))
    return problems + [f"{path}: {hook} recorded, but no longer probed" for hook in extra]
