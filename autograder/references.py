"""Reference images and probe values, from `solutions/`, in `autograder/references/<assignment>/`.

`texgl references [ASSIGNMENT]` writes, for each scene in `autograder/scenes/<assignment>/`, `<scene>.exr`
(linear float, 128²), `probes.npz` (each hook of the solution on the grids of `autograder/grids.py`: the
inputs and the values, a record of what the solution computes, for comparisons without solutions/) and
`manifest.json`: each file's blake2b digest, and that of its sources (scene, the
solution's hook files), so a test can tell stale references. llvmpipe renders bit-identically across runs and
processes, so `check` re-renders in memory and expects the very same pixels.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from autograder import recording
from autograder.plugin import DEFAULT_SIZE, REFERENCES, SCENES
from autograder.sandbox import Sandbox
from framework.hooks import SOLUTIONS


def _digest(data: bytes) -> str:
    return hashlib.blake2b(data, digest_size=16).hexdigest()


def assignments() -> list[str]:
    return sorted(p.name for p in SCENES.iterdir() if p.is_dir())


def render_all(assignment: str, sandbox: Sandbox) -> dict[str, np.ndarray]:
    sandbox.load(SOLUTIONS / assignment)
    return {p.stem: sandbox.render(p, DEFAULT_SIZE) for p in sorted((SCENES / assignment).glob("*.toml"))}


def probe_sets(assignment: str) -> dict[str, tuple[list[np.ndarray], np.ndarray | None]]:
    """hook → (args, texture): the inputs recorded in probes.npz."""
    from autograder import grids
    from framework.hookspec import HOOKS

    tex = grids.texture()
    st = grids.sample_points()
    both = np.concatenate([np.zeros(len(st)), np.ones(len(st))]).astype(np.float32)
    sets = {
        "cylinder_uv": ([np.concatenate([grids.circle(), grids.seam(), grids.axis()])], None),
        "sphere_uv": ([np.concatenate([grids.sphere(), grids.near_poles()])], None),
        "planar_uv": ([grids.square()], None),
        "tile_index": (list(grids.tiling()), None),
        "wrap_texel": (list(grids.wrap_indices()), None),
    }
    sets["cylinder_uv_atan"] = sets["cylinder_uv"]
    for hook in ("sample_nearest", "sample_bilinear", "sample_hermite"):
        sets[hook] = ([np.concatenate([st, st]), both], tex)
    return {h: v for h, v in sets.items() if h in HOOKS and HOOKS[h].assignment == assignment}


def probe_all(assignment: str, sandbox: Sandbox) -> dict[str, np.ndarray]:
    sandbox.load(SOLUTIONS / assignment)
    out = {}
    for hook, (args, texture) in probe_sets(assignment).items():
        for k, a in enumerate(args):
            out[f"{hook}.arg{k}"] = np.asarray(a, np.float32)
        if texture is not None:
            out[f"{hook}.texture"] = texture
        out[f"{hook}.values"] = sandbox.probe(hook, args, texture=texture).values
    return out


def sources(assignment: str) -> dict[str, str]:
    """Digests of what the references are made from: the scenes and the solution's hook files."""
    out = {f"scenes/{assignment}/{p.name}": _digest(p.read_bytes()) for p in sorted((SCENES / assignment).glob("*.toml"))}
    for p in sorted((SOLUTIONS / assignment).iterdir()):
        if p.is_file() and p.suffix in (".glsl", ".py"):
            out[f"solutions/{assignment}/{p.name}"] = _digest(p.read_bytes())
    return out


def write(assignment: str, sandbox: Sandbox) -> list[Path]:
    from framework.textures.image_file import write_image

    folder = REFERENCES / assignment
    folder.mkdir(parents=True, exist_ok=True)
    images = render_all(assignment, sandbox)
    written, manifest = [], {"size": list(DEFAULT_SIZE), "images": {}, "sources": sources(assignment)}
    for name, pixels in images.items():
        path = folder / f"{name}.exr"
        write_image(path, pixels)
        manifest["images"][path.name] = _digest(np.ascontiguousarray(pixels).tobytes())
        written.append(path)
    recording.record(assignment, folder, SOLUTIONS / assignment)
    written += [folder / recording.NPZ, folder / recording.INDEX]
    probes = probe_all(assignment, sandbox)
    np.savez_compressed(folder / "probes.npz", **probes)
    manifest["probes"] = {k: _digest(v.tobytes()) for k, v in sorted(probes.items())}
    written.append(folder / "probes.npz")
    for old in folder.glob("*.exr"):
        if old.stem not in images:
            old.unlink()
    (folder / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return written


def check(assignment: str, sandbox: Sandbox) -> list[str]:
    """Problems with the committed references (empty when they are up to date)."""
    from framework.textures.image_file import read_image

    folder = REFERENCES / assignment
    manifest_file = folder / "manifest.json"
    if not manifest_file.is_file():
        return [f"{assignment}: no manifest: run `texgl references {assignment}`"]
    manifest = json.loads(manifest_file.read_text())
    problems = recording.check(assignment, SOLUTIONS / assignment)
    fresh = probe_all(assignment, sandbox)
    if manifest.get("probes") != {k: _digest(v.tobytes()) for k, v in sorted(fresh.items())}:
        problems.append(f"{folder / 'probes.npz'}: the solution's probe values differ from the recorded ones")
    if manifest.get("sources") != sources(assignment):
        problems.append(f"{assignment}: scenes or solutions changed since the references were made")
    for name, pixels in render_all(assignment, sandbox).items():
        path = folder / f"{name}.exr"
        if not path.is_file():
            problems.append(f"{path}: missing")
            continue
        stored = read_image(path)
        if manifest["images"].get(path.name) != _digest(np.ascontiguousarray(pixels).tobytes()):
            problems.append(f"{path}: the manifest's digest differs from a fresh render")
        if stored.shape != pixels.shape or not np.array_equal(stored, pixels):
            diff = np.abs(stored - pixels).max() if stored.shape == pixels.shape else "size"
            problems.append(f"{path}: differs from a fresh render (max {diff})")
    return problems
