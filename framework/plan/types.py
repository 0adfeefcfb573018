"""What a plan is made of: frozen dataclasses, printable as JSON (`texgl render --plan`).

The renderer only carries a plan out; feature units (framework/features/) decide what goes in it.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field

Params = tuple[tuple[str, object], ...]  # sorted (name, value) pairs: hashable, so equal entries are shared


@dataclass(frozen=True)
class MeshPlan:
    shape: str
    params: Params
    file: str | None
    attributes: tuple[str, ...] = ()  # beyond position, normal and uv: e.g. "tangents" (only when a unit needs them)
    tessellation: int = 1  # each triangle cut into tessellation² (geometry/tessellate.py; a displacement asks)


@dataclass(frozen=True)
class TexturePlan:
    """One texture's pixels (its source) and how GL samples them."""

    image: str | None  # an absolute path, or
    procedural: str | None  # a procedure's name, with its params
    params: Params
    where: str = field(compare=False)  # the first object's key path, for errors; not part of equality,
    # so objects sharing a texture share one entry
    filter: str
    wrap: str
    mipmaps: bool  # a mip pyramid only when the filter minifies through one
    anisotropy: float
    prefiltered: str | None = None  # 03: "mip_pyramid", "rip_map" or "sat", built by `builder` (a numpy hook)
    builder: str | None = None


@dataclass(frozen=True)
class ProgramPlan:
    """A shader variant: the pieces of each stage, their defines (both stages), and the hook files they include."""

    pieces: tuple[str, ...]  # fragment stage, surface_main.glsl last
    defines: tuple[tuple[str, str], ...]
    hooks: tuple[str, ...]
    vertex_pieces: tuple[str, ...] = ("surface_vertex.glsl",)  # surface_vertex.glsl last


@dataclass(frozen=True)
class DrawPlan:
    object: int
    mesh: int
    program: int
    units: Params = ()  # each feature unit's per-draw data, by the unit's name

    def unit(self, name: str) -> object | None:
        return dict(self.units).get(name)

    @property
    def texture(self) -> int | None:
        """The surface texture's index in `RenderPlan.textures` (the texture unit's data)."""
        return self.unit("texture")


@dataclass(frozen=True)
class PassPlan:
    """One step of a frame, carried out by the runner registered for `kind` (framework/passes/)."""

    kind: str
    feature: str  # the unit that asked for it; "core" for surfaces and readback
    params: Params = ()

    def param(self, name: str, default: object = None) -> object:
        return dict(self.params).get(name, default)


CORE_PASSES = (PassPlan("surfaces", "core"), PassPlan("readback", "core"))


@dataclass(frozen=True)
class RenderPlan:
    scene: str
    size: tuple[int, int]
    features: tuple[str, ...]
    meshes: tuple[MeshPlan, ...]
    textures: tuple[TexturePlan, ...]
    programs: tuple[ProgramPlan, ...]
    draws: tuple[DrawPlan, ...]
    passes: tuple[PassPlan, ...]
    units: Params = ()  # each feature unit's scene-level data, by the unit's name

    def unit(self, name: str) -> object | None:
        return dict(self.units).get(name)

    def hook_files(self) -> tuple[str, ...]:
        """The hook files ("assignment/file") the plan names: its programs' and its textures' builders (a unit
        may call another at render time: framework.hooks.resolver's `required` covers those)."""
        named = [h for p in self.programs for h in p.hooks] + [t.builder for t in self.textures if t.builder]
        return tuple(dict.fromkeys(named))

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2, default=str)


@dataclass
class Part:
    """What one unit adds to one object's draw: the program variant's pieces and defines, the mesh's attributes,
    and the unit's own data for `bind` (hashable: a frozen dataclass, an int…)."""

    defines: dict[str, str] = field(default_factory=dict)
    pieces: list[str] = field(default_factory=list)  # fragment, between lighting.glsl and surface_main.glsl
    vertex_pieces: list[str] = field(default_factory=list)  # before surface_vertex.glsl
    hooks: list[str] = field(default_factory=list)  # "assignment/file", included as "hooks/<file>"
    attributes: list[str] = field(default_factory=list)  # mesh attributes beyond position, normal, uv
    tessellation: int = 1  # the mesh's triangles cut into tessellation² (the finest any unit asks for)
    data: object = None
