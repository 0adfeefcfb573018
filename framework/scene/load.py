"""TOML → `Scene`. Untrusted input: every error names the file, the key path, what was found and what is allowed.

Each section has a reader function; `_Table` tracks the key path, checks types and reports unknown keys with a
"did you mean". Later features add a key to a section's reader and a field to its dataclass, nothing else.
"""

from __future__ import annotations

import inspect
import math
import sys
from pathlib import Path
from typing import Any, Callable

from framework.errors import TexglError, did_you_mean
from framework.scene import schema as s

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10 (Gradescope's Ubuntu 22.04): tomli, which became tomllib, with the same API
    import tomli as tomllib

MAX_SIDE = 8192  # pixels per side of a render: a float32 RGBA target of 8192² is already 1 GiB
MAX_OBJECTS = 256
_MISSING = object()

# Each shape's parameters and their types (the geometry builders' keyword arguments).
SHAPE_PARAMS: dict[str, dict[str, type]] = {
    "plane": {"size": float, "segments": int},
    "cube": {"size": float},
    "sphere": {"radius": float, "segments": int, "rings": int},
    "cylinder": {"radius": float, "height": float, "segments": int, "caps": bool},
    "torus": {"major": float, "minor": float, "segments": int, "rings": int},
    "teapot": {"resolution": int},
    "obj": {},
}


def _type_name(value: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "an array",
            dict: "a table"}.get(type(value), type(value).__name__)


class _Table:
    """One TOML table being read: `get` each known key, then `done()` rejects the keys nobody asked for."""

    def __init__(self, data: dict, file: Path, path: str) -> None:
        self.data, self.file, self.path, self.known = data, file, path, []

    def where(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def error(self, key: str, message: str) -> TexglError:
        return TexglError(message, file=self.file, where=self.where(key))

    def get(self, key: str, kind: str, default: Any = _MISSING, *, allowed: tuple[str, ...] = (),
            check: Callable[[Any], str | None] | None = None) -> Any:
        self.known.append(key)
        if key not in self.data:
            if default is _MISSING:
                raise self.error(key, f"missing; expected {kind}" + (f" ({', '.join(allowed)})" if allowed else ""))
            return default
        value = _convert(self.data[key], kind)
        if value is None:
            raise self.error(key, f"expected {kind}, found {_type_name(self.data[key])} {self.data[key]!r}")
        if allowed and value not in allowed:
            raise self.error(key, f'"{value}" is not allowed; allowed: {", ".join(allowed)}{did_you_mean(value, allowed)}')
        problem = check(value) if check else None
        if problem:
            raise self.error(key, f"{self.data[key]!r}: {problem}")
        return value

    def table(self, key: str) -> "_Table | None":
        self.known.append(key)
        if key not in self.data:
            return None
        if not isinstance(self.data[key], dict):
            raise self.error(key, f"expected a table, found {_type_name(self.data[key])}")
        return _Table(self.data[key], self.file, self.where(key))

    def tables(self, key: str, limit: int) -> list["_Table"]:
        self.known.append(key)
        items = self.data.get(key, [])
        if not isinstance(items, list) or not all(isinstance(t, dict) for t in items):
            raise self.error(key, f"expected an array of tables ([[{key}]]), found {_type_name(items)}")
        if len(items) > limit:
            raise self.error(key, f"{len(items)} entries; at most {limit} are allowed")
        return [_Table(t, self.file, f"{self.where(key)}[{i}]") for i, t in enumerate(items)]

    def done(self) -> None:
        for key in self.data:
            if key not in self.known:
                raise self.error(key, "unknown key; allowed here: " + ", ".join(self.known) + did_you_mean(key, self.known))


def _number(v: Any) -> float | None:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return None
    return float(v)


def _convert(value: Any, kind: str) -> Any:
    """The value as `kind`, or None when it is not one. Kinds: number, integer, string, boolean, vec2, vec3."""
    if kind == "a number":
        return _number(value)
    if kind == "an integer":
        return value if isinstance(value, int) and not isinstance(value, bool) else None
    if kind == "a string":
        return value if isinstance(value, str) else None
    if kind == "a boolean":
        return value if isinstance(value, bool) else None
    if kind in ("2 numbers", "3 numbers"):
        n = int(kind[0])
        if isinstance(value, list) and len(value) == n:
            nums = tuple(_number(v) for v in value)
            return None if None in nums else nums
        return None
    if kind == "2 integers":
        ok = isinstance(value, list) and len(value) == 2 and all(isinstance(v, int) and not isinstance(v, bool) for v in value)
        return tuple(value) if ok else None
    raise AssertionError(kind)


def _positive(v: float) -> str | None:
    return None if v > 0 else "must be greater than 0"


def _non_negative(v: float) -> str | None:
    return None if v >= 0 else "must be 0 or more"


def _fov(v: float) -> str | None:
    return None if 0 < v < 180 else "the vertical field of view must be between 0 and 180 degrees (exclusive)"


def _image_size(v: tuple[int, int]) -> str | None:
    if all(1 <= side <= MAX_SIDE for side in v):
        return None
    return f"width and height must each be 1 to {MAX_SIDE} pixels"


def _not_zero(v: tuple[float, ...]) -> str | None:
    return None if any(c != 0 for c in v) else "must not be the zero vector"


def parse_size(text: str, where: str = "--size") -> tuple[int, int]:
    """'WxH' from the command line, checked like the scene's `size`."""
    try:
        w, h = (int(p) for p in text.lower().split("x"))
    except ValueError:
        raise TexglError(f'"{text}": expected WIDTHxHEIGHT, for example 512x512', where=where) from None
    problem = _image_size((w, h))
    if problem:
        raise TexglError(f'"{text}": {problem}', where=where)
    return w, h


def _resolve(t: _Table, key: str, base: Path) -> Path:
    text = t.get(key, "a string")
    path = (base / text).resolve()
    if not path.is_file():
        raise t.error(key, f'file "{text}" not found (resolved to {path})')
    return path


def _camera(t: _Table | None) -> s.Camera:
    if t is None:
        return s.Camera()
    d = s.Camera()
    cam = s.Camera(
        kind=t.get("type", "a string", d.kind, allowed=s.CAMERAS),
        eye=t.get("eye", "3 numbers", d.eye), target=t.get("target", "3 numbers", d.target),
        up=t.get("up", "3 numbers", d.up, check=_not_zero), fov=t.get("fov", "a number", d.fov, check=_fov),
        height=t.get("height", "a number", d.height, check=_positive),
        near=t.get("near", "a number", d.near, check=_positive), far=t.get("far", "a number", d.far, check=_positive),
    )
    t.done()
    if cam.far <= cam.near:
        raise t.error("far", f"{cam.far} must be greater than near ({cam.near})")
    if cam.eye == cam.target:
        raise t.error("target", "must differ from eye")
    return cam


def _light(t: _Table) -> s.Light:
    d = s.Light()
    light = s.Light(
        kind=t.get("type", "a string", d.kind, allowed=s.LIGHTS),
        direction=t.get("direction", "3 numbers", d.direction, check=_not_zero),
        position=t.get("position", "3 numbers", d.position), colour=t.get("colour", "3 numbers", d.colour),
        intensity=t.get("intensity", "a number", d.intensity, check=_non_negative),
    )
    t.done()
    return light


def _params(t: _Table | None, allowed: dict[str, type] | Callable, what: str) -> tuple[tuple[str, object], ...]:
    """A `params` table checked against a dict of name → type, or against a function's keyword arguments."""
    if t is None:
        return ()
    if callable(allowed):
        names = [p for p in inspect.signature(allowed).parameters]
        kinds = {p: None for p in names}
    else:
        kinds = dict(allowed)
    out = []
    for key, value in sorted(t.data.items()):
        if key not in kinds:
            listed = ", ".join(kinds) or "none"
            raise t.error(key, f"unknown parameter for {what}; allowed: {listed}{did_you_mean(key, list(kinds))}")
        kind = kinds[key]
        if kind is float and _number(value) is None:
            raise t.error(key, f"expected a number, found {_type_name(value)} {value!r}")
        if kind is int and _convert(value, "an integer") is None:
            raise t.error(key, f"expected an integer, found {_type_name(value)} {value!r}")
        if kind is bool and not isinstance(value, bool):
            raise t.error(key, f"expected a boolean, found {_type_name(value)} {value!r}")
        out.append((key, _frozen(value)))
    return tuple(out)


def _frozen(value: Any) -> Any:
    """Arrays as tuples, so a scene's parameters can key caches (the dataclasses are frozen)."""
    return tuple(_frozen(v) for v in value) if isinstance(value, list) else value


def _texture(t: _Table, base: Path) -> s.Texture:
    from framework.textures.procedural import PROCEDURAL

    d = s.Texture()
    has_image, has_proc = "image" in t.data, "procedural" in t.data
    if has_image == has_proc:
        raise TexglError("give exactly one of image (a file) or procedural (" + ", ".join(PROCEDURAL) + ")",
                         file=t.file, where=t.path)
    image = _resolve(t, "image", base) if has_image else None
    procedural = t.get("procedural", "a string", None, allowed=tuple(PROCEDURAL))
    params = _params(t.table("params"), PROCEDURAL[procedural], f'procedural "{procedural}"') if procedural else ()
    tex = s.Texture(
        image=image, procedural=procedural, params=params,
        mapping=t.get("mapping", "a string", d.mapping, allowed=s.MAPPINGS),
        repeat=t.get("repeat", "2 numbers", d.repeat, check=lambda v: None if all(c > 0 for c in v) else "must be > 0"),
        filter=t.get("filter", "a string", d.filter, allowed=s.FILTERS),
        wrap=t.get("wrap", "a string", d.wrap, allowed=s.WRAPS),
        derivatives=t.get("derivatives", "a string", d.derivatives, allowed=s.DERIVATIVES),
        anisotropy=t.get("anisotropy", "a number", d.anisotropy,
                         check=lambda v: None if 1 <= v <= 16 else "must be between 1 and 16"),
        lod_bias=t.get("lod_bias", "a number", d.lod_bias, check=lambda v: None if abs(v) <= s.MAX_LOD_BIAS
                       else f"must be between -{s.MAX_LOD_BIAS:g} and {s.MAX_LOD_BIAS:g}"),
    )
    t.done()
    if tex.lod_bias and tex.filter not in s.LOD_FILTERS:
        raise t.error("lod_bias", f'shifts the mip level, and filter "{tex.filter}" has none; '
                      f'it applies to: {", ".join(s.LOD_FILTERS)}')
    return tex


def _material(t: _Table | None, base: Path) -> s.Material:
    if t is None:
        return s.Material()
    d = s.Material()
    tex = t.table("texture")
    mat = s.Material(
        shading=t.get("shading", "a string", d.shading, allowed=s.SHADINGS),
        colour=t.get("colour", "3 numbers", d.colour), ambient=t.get("ambient", "a number", d.ambient, check=_non_negative),
        specular=t.get("specular", "a number", d.specular, check=_non_negative),
        shininess=t.get("shininess", "a number", d.shininess, check=_positive),
        texture=_texture(tex, base) if tex is not None else None,
    )
    t.done()
    return mat


def _transform(t: _Table | None) -> s.Transform:
    if t is None:
        return s.Transform()
    d = s.Transform()
    scale = t.data.get("scale")
    if _number(scale) is not None:  # a single number scales uniformly
        t.data = dict(t.data, scale=[scale] * 3)
    tr = s.Transform(
        translate=t.get("translate", "3 numbers", d.translate), rotate=t.get("rotate", "3 numbers", d.rotate),
        scale=t.get("scale", "3 numbers", d.scale,
                    check=lambda v: None if all(c != 0 for c in v) else "no component may be 0"),
    )
    t.done()
    return tr


def _object(t: _Table, base: Path) -> s.Object:
    shape = t.get("shape", "a string", allowed=s.SHAPES)
    file = _resolve(t, "file", base) if shape == "obj" else None
    if shape != "obj" and "file" in t.data:
        raise t.error("file", f'only shape = "obj" reads a file; this object is a {shape}')
    obj = s.Object(
        shape=shape, file=file, params=_params(t.table("params"), SHAPE_PARAMS[shape], f'shape "{shape}"'),
        transform=_transform(t.table("transform")), material=_material(t.table("material"), base),
    )
    t.done()
    return obj


def parse_scene(text: str, path: Path) -> s.Scene:
    """Validate TOML text as the scene at `path` (relative files resolve against its folder)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise TexglError(f"not valid TOML: {error}", file=path) from None
    t = _Table(data, path, "")
    base = path.parent
    d = s.Scene(path=path)
    scene = s.Scene(
        path=path,
        size=t.get("size", "2 integers", d.size, check=_image_size),
        background=t.get("background", "3 numbers", d.background),
        assignment=t.get("assignment", "a string", None),
        camera=_camera(t.table("camera")),
        lights=tuple(_light(x) for x in t.tables("lights", 16)) if "lights" in data else d.lights,
        objects=tuple(_object(x, base) for x in t.tables("objects", MAX_OBJECTS)),
    )
    t.done()
    return scene


def load_scene(path: str | Path) -> s.Scene:
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise TexglError(f"scene file not found (resolved to {path.resolve()})", file=path) from None
    except OSError as error:
        raise TexglError(f"cannot read the scene file: {error.strerror}", file=path) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise TexglError(f"not UTF-8 text (byte {error.start}); a scene is a TOML file", file=path) from None
    return parse_scene(text, path.resolve())
