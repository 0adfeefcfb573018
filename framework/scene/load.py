"""TOML → `Scene`. Untrusted input: every error names the file, the key path, what was found and what is allowed.

`_read` walks a dataclass's fields (their metadata says which key each one is, and what it holds: schema.py),
reading each value through its kind (values.py), so a kind is checked in one place for every key that holds it.
`_Table` tracks the key path and reports unknown keys with a "did you mean". The checks that involve several
keys of a section are in `_CHECKS`. A later feature adds a field to a dataclass, and a check if it needs one.
"""

from __future__ import annotations

import math

import sys
from dataclasses import MISSING, Field, fields
from pathlib import Path
from typing import Any, Callable

from framework.errors import TexglError, did_you_mean
from framework.geometry import MAX_VERTICES, vertex_count
from framework.scene import schema as s
from framework.scene.params import Params
from framework.scene.values import File, Invalid, Kind, type_name

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10 (Gradescope's Ubuntu 22.04): tomli, which became tomllib, with the same API
    import tomli as tomllib

MAX_SCENE_BYTES = 1 << 20  # a scene is a few hundred lines; a larger file is not one
_MISSING = object()


class _Table:
    """One TOML table being read: `get` each known key, then `done()` rejects the keys nobody asked for."""

    def __init__(self, data: dict, file: Path, path: str) -> None:
        self.data, self.file, self.path, self.known = data, file, path, []

    def where(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def error(self, key: str, message: str) -> TexglError:
        return TexglError(message, file=self.file, where=self.where(key))

    def get(self, key: str, kind: Kind, default: Any = _MISSING) -> Any:
        self.known.append(key)
        if key not in self.data:
            if default is _MISSING:
                raise self.error(key, f"missing; expected {kind.allowed}")
            return default
        try:
            value = kind.read(self.data[key])
        except Invalid as invalid:
            raise self.error(key + invalid.suffix, invalid.message) from None
        return self._resolve(key, value) if isinstance(kind, File) else value

    def _resolve(self, key: str, text: str) -> Path:
        path = (self.file.parent / text).resolve()
        if path.is_dir():
            raise self.error(key, f'"{text}" is a folder (resolved to {path}); expected a file')
        if not path.is_file():
            raise self.error(key, f'file "{text}" not found (resolved to {path})')
        return path

    def table(self, key: str) -> "_Table | None":
        self.known.append(key)
        if key not in self.data:
            return None
        if not isinstance(self.data[key], dict):
            raise self.error(key, f"expected a table, found {type_name(self.data[key])}")
        return _Table(self.data[key], self.file, self.where(key))

    def tables(self, key: str, limit: int) -> list["_Table"]:
        self.known.append(key)
        items = self.data.get(key, [])
        if not isinstance(items, list) or not all(isinstance(t, dict) for t in items):
            raise self.error(key, f"expected an array of tables ([[{key}]]), found {type_name(items)}")
        if len(items) > limit:
            raise self.error(key, f"{len(items)} entries; at most {limit} are allowed")
        return [_Table(t, self.file, f"{self.where(key)}[{i}]") for i, t in enumerate(items)]

    def done(self) -> None:
        for key in self.data:
            if key not in self.known:
                raise self.error(key, "unknown key; allowed here: " + ", ".join(self.known) + did_you_mean(key, self.known))


def _default(f: Field) -> Any:
    if f.default is not MISSING:
        return f.default
    return f.default_factory() if f.default_factory is not MISSING else _MISSING


def _params(t: _Table | None, spec: Params | None, what: str) -> tuple[tuple[str, object], ...]:
    """A `params` table: each parameter read through its kind, then the checks across them (defaults filled
    in), sorted by name so a scene's parameters can key caches."""
    if t is None:
        return ()
    if spec is None:
        raise TexglError(f"{what} takes no params", file=t.file, where=t.path)
    given = {}
    for name, raw in t.data.items():
        if name not in spec.kinds:
            listed = ", ".join(spec.kinds) or "none"
            raise t.error(name, f"unknown parameter for {what}; allowed: {listed}"
                          f"{did_you_mean(name, list(spec.kinds))}")
        given[name] = t.get(name, spec.kinds[name])
    complete = spec.complete(given)
    for check in spec.checks:
        problem = check(complete)
        if problem:
            raise t.error(*problem)
    return tuple(sorted(given.items()))


def _read(cls: type, t: _Table, **given: Any) -> Any:
    """A `cls` from its table: every field that is a key, by its metadata (schema.py), then `cls`'s checks."""
    values = dict(given)
    for f in fields(cls):
        meta = f.metadata
        name = meta.get("key") or f.name
        if "kind" in meta:
            values[f.name] = t.get(name, meta["kind"], _default(f))
        elif "table" in meta:
            sub = t.table(name)
            values[f.name] = _default(f) if sub is None else _read(meta["table"], sub)
        elif "tables" in meta:
            items = t.tables(name, meta["limit"])
            values[f.name] = tuple(_read(meta["tables"], x) for x in items) if name in t.data else _default(f)
        elif "params" in meta:
            owner = values[meta["of"]]
            what = f'{meta["of"]} "{owner}"' if owner else f"a texture without {meta['of']}"
            values[f.name] = _params(t.table(name), meta["params"].get(owner), what)
    t.done()
    result = cls(**values)
    if cls in _CHECKS:
        _CHECKS[cls](result, t)
    return result


def _check_camera(cam: s.Camera, t: _Table) -> None:
    if cam.far <= cam.near:
        raise t.error("far", f"{cam.far} must be greater than near ({cam.near})")
    if cam.eye == cam.target:
        raise t.error("target", "must differ from eye")


def _check_texture(tex: s.Texture, t: _Table) -> None:
    if (tex.image is None) == (tex.procedural is None):
        raise TexglError("give exactly one of image (a file) or procedural (" + ", ".join(s.PROCEDURES) + ")",
                         file=t.file, where=t.path)
    if tex.lod_bias and tex.filter not in s.LOD_FILTERS:
        raise t.error("lod_bias", f'shifts the mip level, and filter "{tex.filter}" has none; '
                      f'it applies to: {", ".join(s.LOD_FILTERS)}')


def _check_bump(bump: s.Bump, t: _Table) -> None:
    if (bump.image is None) == (bump.procedural is None):
        raise TexglError("give exactly one of image (a file of heights) or procedural (" + ", ".join(s.PROCEDURES)
                         + ")", file=t.file, where=t.path)
    if bump.tessellation > 1 and not bump.displace:
        raise t.error("tessellation", "only a displacement (displace = true) needs a finer mesh")


def _check_reflection(refl: s.Reflection, t: _Table) -> None:
    if refl.environment is not None and refl.faces is not None:
        raise TexglError("give at most one of environment (an equirectangular image) or faces (six images); "
                         "neither: the environment is captured from the scene", file=t.file, where=t.path)


def _check_faces(faces: s.CubeFaces, t: _Table) -> None:
    missing = [f.name for f in fields(faces) if getattr(faces, f.name) is None]
    if missing:
        raise TexglError(f"a cube needs all six faces; missing: {', '.join(missing)} (each a file name)",
                         file=t.file, where=t.path)


def _check_object(obj: s.Object, t: _Table) -> None:
    if obj.shape == "obj" and obj.file is None:
        raise t.error("file", 'missing; shape = "obj" reads its mesh from a file (a string)')
    if obj.shape != "obj" and obj.file is not None:
        raise t.error("file", f'only shape = "obj" reads a file; this object is a {obj.shape}')


def _check_scene(scene: s.Scene, t: _Table) -> None:
    """The vertices of all the scene's meshes (each distinct shape and params once, as they are built once)."""
    total, seen = 0, set()
    for i, obj in enumerate(scene.objects):
        bump = obj.material.bump
        k = bump.tessellation if bump is not None and bump.displace else 1
        if obj.shape == "obj" or (obj.shape, obj.params, k) in seen:
            continue  # an OBJ file's size is bounded by its reader
        seen.add((obj.shape, obj.params, k))
        # subdividing cuts each of at most 2·V triangles into (k+1)(k+2)/2 vertices: at most 6k²·V in all
        count = vertex_count(obj.shape, **dict(obj.params)) * (1 if k == 1 else 6 * k * k)
        total += count
        if total > MAX_VERTICES:
            settings = ", ".join(f"{k} = {v!r}" for k, v in obj.params) or "its defaults"
            finer = f", tessellated {k}² (up to 6k² times its vertices)," if k > 1 else ""
            raise t.error(f"objects[{i}].params", f"this {obj.shape} ({settings}){finer} has {count:,} vertices, "
                          f"which brings the scene to {total:,}; a scene has at most {MAX_VERTICES:,}")
    _check_store(scene, t)


def _check_material(mat: s.Material, t: _Table) -> None:
    if mat.texture is not None and mat.solid is not None:
        raise t.error("solid", "a material has one albedo texture: a 2D [texture] or a 3D [solid], not both "
                      "(the solid texture replaces the 2D texture's albedo)")


def _check_solid(solid: s.Solid, t: _Table) -> None:
    if (solid.procedure == "volume") != (solid.volume is not None):
        raise t.error("volume", 'procedure = "volume" reads a volume file, and only it: give both or neither '
                      f'(this solid is procedure "{solid.procedure}"' +
                      (", with no volume)" if solid.volume is None else f", with volume {solid.volume.name})"))


AA_STORE_TEXELS = 2**25  # 06's sample store: every sample of a frame kept, float32 RGBA (512 MiB at most)


def _check_store(scene: s.Scene, t: _Table) -> None:
    """06_antialiasing keeps every sample of the frame (framework/features/antialiasing/store.py)."""
    aa = scene.antialiasing
    if aa is None or aa.pattern == "msaa":
        return
    count = 4 ** aa.levels[1] if aa.pattern == "adaptive" else aa.samples
    n = math.ceil(math.sqrt(count))
    w, h = scene.size
    if w * n > 16384 or h * n > 16384 or w * h * n * n > AA_STORE_TEXELS:
        raise t.error("antialiasing", f"{count} samples a pixel at {w}×{h} keep {w * h * n * n:,} samples; at most "
                      f"{AA_STORE_TEXELS:,} (and 16384 / {n} = {16384 // n} pixels a side): fewer samples or a "
                      "smaller size")


def _check_antialiasing(aa: s.Antialiasing, t: _Table) -> None:
    """06_antialiasing: a square count for the grids, GL's MSAA counts, adaptive levels in order."""
    if aa.pattern in ("regular", "jittered") and round(aa.samples ** 0.5) ** 2 != aa.samples:
        raise t.error("samples", f"{aa.samples} is not a square; pattern \"{aa.pattern}\" takes n² samples "
                      "(1, 4, 9, 16, … 256)")
    if aa.pattern == "msaa" and aa.samples not in (2, 4, 8, 16):
        raise t.error("samples", f"{aa.samples}: GL's multisampling takes 2, 4, 8 or 16")
    low, high = aa.levels
    if low > high:
        raise t.error("levels", f"(min, max) = ({low}, {high}): min must not exceed max")
    if aa.tile > 1 and aa.pattern not in ("jittered", "random"):
        raise t.error("tile", f"{aa.tile}: only the jittered and random patterns differ from pixel to pixel")
    if (aa.spread > 0 or not aa.recheck) and aa.pattern != "adaptive":
        key = "spread" if aa.spread > 0 else "recheck"
        raise t.error(key, f"{key} sets how adaptive supersampling subdivides; pattern \"{aa.pattern}\" does not "
                      "subdivide")
    if aa.pattern == "adaptive" and low == 0 and high > 0:
        raise t.error("levels", "min 0 with max > 0: one sample has no neighbour to compare; start at min 1")


_CHECKS: dict[type, Callable[[Any, _Table], None]] = {
    s.Camera: _check_camera, s.Texture: _check_texture, s.Object: _check_object, s.Scene: _check_scene,
    s.Bump: _check_bump,
    s.Material: _check_material, s.Solid: _check_solid,
    s.Reflection: _check_reflection, s.CubeFaces: _check_faces,
    s.Antialiasing: _check_antialiasing,
}


def parse_size(text: str, where: str = "--size") -> tuple[int, int]:
    """'WxH' from the command line, checked like the scene's `size`."""
    try:
        w, h = (int(p) for p in text.lower().split("x"))
    except ValueError:
        raise TexglError(f'"{text}": expected WIDTHxHEIGHT, for example 512x512', where=where) from None
    try:
        return s.RENDER_SIZE.read([w, h])
    except Invalid as invalid:
        raise TexglError(f'"{text}": {"width" if invalid.suffix == "[0]" else "height"} {invalid.message}',
                         where=where) from None


def parse_scene(text: str, path: Path) -> s.Scene:
    """Validate TOML text as the scene at `path` (relative files resolve against its folder)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise TexglError(f"not valid TOML: {error}", file=path) from None
    return _read(s.Scene, _Table(data, path, ""), path=path)


def load_scene(path: str | Path) -> s.Scene:
    path = Path(path)
    try:
        with path.open("rb") as stream:
            raw = stream.read(MAX_SCENE_BYTES + 1)
    except FileNotFoundError:
        raise TexglError(f"scene file not found (resolved to {path.resolve()})", file=path) from None
    except OSError as error:
        raise TexglError(f"cannot read the scene file: {error.strerror}", file=path) from None
    if len(raw) > MAX_SCENE_BYTES:
        raise TexglError(f"larger than {MAX_SCENE_BYTES >> 10} KiB: not a scene file", file=path)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise TexglError(f"not UTF-8 text (byte {error.start}); a scene is a TOML file", file=path) from None
    return parse_scene(text, path.resolve())
