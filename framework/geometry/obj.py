"""A Wavefront OBJ reader for the subset scenes need: positions, uvs, normals and polygonal faces.

OBJ files come from students and the internet, so this treats them as untrusted: every problem becomes a
TexglError naming the file, the line, what was found and what is allowed, and the file's size is capped.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import TexglError
from .mesh import Mesh
from .tangents import from_triangles

MAX_MAGNITUDE = 1e6  # scene/values.py's bound on scene numbers (that module imports this one's package)
MAX_ELEMENTS = 10_000_000  # per list (v, vt, vn, triangles): far beyond any teaching model, bounded memory
MAX_LINE_BYTES = 1 << 20

# statement -> (numbers required, numbers kept, name used in messages); the order v, vt, vn is also the
# order of the fields in a face corner v/vt/vn.
_ATTRIBUTES = {
    "v": (3, 3, "vertices (v)"),
    "vt": (1, 2, "texture coordinates (vt)"),
    "vn": (3, 3, "normals (vn)"),
}


class _Reader:
    """The parse state: the three attribute lists, the de-duplicated corners and the triangles so far."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.line = 0
        self.lists: dict[str, list[tuple[float, ...]]] = {key: [] for key in _ATTRIBUTES}
        self.corners: dict[tuple[int, int, int], int] = {}  # (v, vt, vn), -1 where absent -> vertex index
        self.triangles: list[tuple[int, int, int]] = []

    def error(self, message: str) -> TexglError:
        return TexglError(message, file=self.path, where=f"line {self.line}")

    def number(self, text: str, statement: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise self.error(f"malformed number {text!r} in a '{statement}' statement: expected a decimal "
                             f"number such as 0.5 or -1e-3") from None
        if not math.isfinite(value):
            raise self.error(f"number {text!r} in a '{statement}' statement is not finite: "
                             f"only finite decimal numbers are allowed")
        if abs(value) > MAX_MAGNITUDE:  # as scene numbers: keeps solid textures' p·scale within their contracts
            raise self.error(f"number {text!r} in a '{statement}' statement: magnitude above {MAX_MAGNITUDE:g} "
                             f"(float32 keeps 7 digits: larger values are not precise enough)")
        return value

    def attribute(self, statement: str, fields: list[str]) -> None:
        required, kept, name = _ATTRIBUTES[statement]
        if len(fields) < required:
            raise self.error(f"'{statement}' needs at least {required} numbers, found {len(fields)}")
        target = self.lists[statement]
        if len(target) >= MAX_ELEMENTS:
            raise self.error(f"more than {MAX_ELEMENTS:,} {name}: the file is too large for texgl")
        values = [self.number(text, statement) for text in fields[:kept]]
        target.append(tuple(values + [0.0] * (kept - len(values))))

    def index(self, text: str, statement: str) -> int:
        """A 0-based index into lists[statement] from OBJ's 1-based or negative (relative) form."""
        name = _ATTRIBUTES[statement][2]
        count = len(self.lists[statement])
        try:
            value = int(text)
        except ValueError:
            raise self.error(f"malformed face index {text!r}: expected a whole number such as 3 or -1") from None
        if value == 0:
            raise self.error(f"face index 0 is not allowed: OBJ {name} are numbered from 1 (or -1 backwards)")
        resolved = value - 1 if value > 0 else count + value
        if not 0 <= resolved < count:
            raise self.error(f"face index {value} out of range: the file has {count} {name} so far")
        return resolved

    def corner(self, text: str) -> int:
        """The mesh vertex for one face corner 'v', 'v/vt', 'v//vn' or 'v/vt/vn', shared with equal corners."""
        parts = text.split("/")
        if len(parts) > 3 or not parts[0]:
            raise self.error(f"malformed face corner {text!r}: expected v, v/vt, v//vn or v/vt/vn")
        parts += [""] * (3 - len(parts))
        key = tuple(self.index(part, statement) if part else -1 for part, statement in zip(parts, _ATTRIBUTES))
        return self.corners.setdefault(key, len(self.corners))

    def face(self, fields: list[str]) -> None:
        if len(fields) < 3:
            raise self.error(f"a face needs at least 3 vertices, found {len(fields)}")
        if len(self.triangles) + len(fields) - 2 > MAX_ELEMENTS:
            raise self.error(f"more than {MAX_ELEMENTS:,} triangles: the file is too large for texgl")
        ids = [self.corner(text) for text in fields]
        self.triangles.extend((ids[0], ids[i], ids[i + 1]) for i in range(1, len(ids) - 1))  # fan


def _area_weighted_normals(positions: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Per-position normals as the sum of adjacent face normals weighted by area (the cross product's
    length is twice the area, so summing unnormalised cross products does the weighting)."""
    p0, p1, p2 = (positions[triangles[:, k]] for k in range(3))
    face = np.cross(p1 - p0, p2 - p0)
    summed = np.zeros_like(positions)
    for k in range(3):
        np.add.at(summed, triangles[:, k], face)
    return summed


def _unit(vectors: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Normalise rows; rows of length zero (degenerate faces, zero 'vn') take the fallback row instead."""
    length = np.linalg.norm(vectors, axis=1, keepdims=True)
    return np.where(length > 1e-12, vectors / np.maximum(length, 1e-30), fallback)


def load_obj(path: str | Path) -> Mesh:
    """Read an OBJ file into a Mesh: polygons are fan-triangulated, corners with equal (v, vt, vn) become
    one vertex, missing uvs are (0, 0) (their tangent frames are tangents.py's fallback) and missing normals are area-weighted averages of the faces around
    the position. Statements other than v, vt, vn and f (o, g, s, usemtl, mtllib, ...) are ignored."""
    path = Path(path)
    reader = _Reader(path)
    try:
        with path.open("rb") as stream:
            while raw := stream.readline(MAX_LINE_BYTES + 1):
                reader.line += 1
                if len(raw) > MAX_LINE_BYTES:
                    raise reader.error(f"line longer than {MAX_LINE_BYTES:,} bytes: not an OBJ file texgl can read")
                try:
                    text = raw.decode("utf-8")
                except UnicodeDecodeError as exc:
                    raise reader.error(f"not UTF-8 text ({exc.reason} at byte {exc.start} of the line): "
                                       f"OBJ files must be plain text") from None
                fields = text.split("#", 1)[0].split()
                if not fields:
                    continue
                statement, rest = fields[0], fields[1:]
                if statement in _ATTRIBUTES:
                    reader.attribute(statement, rest)
                elif statement == "f":
                    reader.face(rest)
    except OSError as exc:
        raise TexglError(f"cannot read the file: {exc.strerror or exc}", file=path) from None
    if not reader.triangles:
        raise reader.error("the file has no faces (f): a mesh needs at least one triangle")

    keys = np.array(list(reader.corners), dtype=np.int64)  # dicts keep insertion order = vertex index
    triangles = np.array(reader.triangles, dtype=np.int64)
    all_positions = np.array(reader.lists["v"], dtype=np.float64)
    positions = all_positions[keys[:, 0]]
    uvs = np.zeros((len(keys), 2))
    if reader.lists["vt"]:
        uvs = np.where(keys[:, 1:2] >= 0, np.array(reader.lists["vt"])[keys[:, 1]], 0.0)
    computed = _area_weighted_normals(all_positions, keys[triangles, 0])[keys[:, 0]]
    normals = _unit(computed, np.array([0.0, 0.0, 1.0]))
    if reader.lists["vn"]:
        given = np.array(reader.lists["vn"])[keys[:, 2]]
        normals = np.where(keys[:, 2:3] >= 0, _unit(given, normals), normals)
    return Mesh(
        positions=positions.astype(np.float32),
        normals=normals.astype(np.float32),
        uvs=uvs.astype(np.float32),
        indices=triangles.astype(np.uint32),
        tangents=from_triangles(positions, normals, uvs, triangles),
    )
