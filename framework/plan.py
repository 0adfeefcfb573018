"""Scene → `RenderPlan`: which features the scene uses, so which shader variants, resources and passes.

The plan is data (frozen dataclasses, printable as JSON with `texgl render --plan`); the renderer only
carries it out. A feature the scene does not use has no define, no resource and no pass here.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

from framework.scene.schema import GL_FILTERS, MIP_FILTERS, PREFILTERED, Object, Scene

# The hook file each hook-driven feature includes, as "assignment/file" (framework.hooks resolves it).
MAPPING_HOOKS = "01_mapping/mapping.glsl"
RECONSTRUCTION_HOOKS = "02_reconstruction/reconstruction.glsl"
PREFILTER_HOOKS = "03_prefiltering/prefilter.glsl"
PREFILTER_BUILDERS = "03_prefiltering/prefilter.py"  # numpy hooks: build_mip_pyramid, build_rip_map, build_sat


@dataclass(frozen=True)
class MeshPlan:
    shape: str
    params: tuple[tuple[str, object], ...]
    file: str | None


@dataclass(frozen=True)
class TexturePlan:
    """One texture's pixels (its source) and how GL samples them."""

    image: str | None  # an absolute path, or
    procedural: str | None  # a procedure's name, with its params
    params: tuple[tuple[str, object], ...]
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
    """A shader variant: the fragment pieces, their defines, and the hook files they include."""

    pieces: tuple[str, ...]
    defines: tuple[tuple[str, str], ...]
    hooks: tuple[str, ...]


@dataclass(frozen=True)
class DrawPlan:
    object: int
    mesh: int
    program: int
    texture: int | None


@dataclass(frozen=True)
class RenderPlan:
    scene: str
    size: tuple[int, int]
    features: tuple[str, ...]
    meshes: tuple[MeshPlan, ...]
    textures: tuple[TexturePlan, ...]
    programs: tuple[ProgramPlan, ...]
    draws: tuple[DrawPlan, ...]
    passes: tuple[str, ...]

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2, default=str)


def _program(obj: Object) -> ProgramPlan:
    mat = obj.material
    defines = {f"TEXGL_SHADING_{mat.shading.upper()}": "1"}
    pieces = ["surface_inputs.glsl", "lighting.glsl"]
    hooks: list[str] = []
    tex = mat.texture
    if tex is not None:
        defines["TEXGL_TEXTURE"] = "1"
        if tex.mapping == "uv":
            pieces.append("mapping_uv.glsl")
        else:
            defines[f"TEXGL_MAPPING_{tex.mapping.upper()}"] = "1"
            pieces.append("mapping_hooks.glsl")
            hooks.append(MAPPING_HOOKS)
        if tex.filter in GL_FILTERS:
            if tex.lod_bias:
                defines["TEXGL_LOD_BIAS"] = "1"  # a variant of its own: an unbiased scene compiles as before
            pieces.append("sample_gl.glsl")
        elif tex.filter in PREFILTERED:
            defines[f"TEXGL_FILTER_{tex.filter.upper()}"] = "1"
            defines[f"TEXGL_WRAP_{tex.wrap.upper()}"] = "1"
            if tex.derivatives == "tarini":
                defines["TEXGL_SEAMLESS"] = "1"
            pieces.append("sample_prefiltered.glsl")
            hooks.append(PREFILTER_HOOKS)
        elif tex.filter == "tiling":
            pieces.append("sample_tiling.glsl")
            hooks.append(MAPPING_HOOKS)
        else:
            defines[f"TEXGL_FILTER_{tex.filter.upper()}"] = "1"
            defines[f"TEXGL_WRAP_{tex.wrap.upper()}"] = "1"
            pieces.append("sample_hooks.glsl")
            hooks.append(RECONSTRUCTION_HOOKS)
    pieces.append("surface_main.glsl")
    return ProgramPlan(pieces=tuple(pieces), defines=tuple(sorted(defines.items())), hooks=tuple(dict.fromkeys(hooks)))


def _features(scene: Scene, textures: list[TexturePlan], programs: list[ProgramPlan]) -> tuple[str, ...]:
    found = set()
    for obj in scene.objects:
        found.add(f"shading:{obj.material.shading}")
        tex = obj.material.texture
        if tex is not None:
            found.add(f"mapping:{tex.mapping}")
            found.add(f"filter:{tex.filter}")
    if textures:
        found.add("texture")
    if any(t.mipmaps for t in textures):
        found.add("mipmaps")
    for t in textures:
        if t.prefiltered:
            found.add(f"prefiltered:{t.prefiltered}")
    if any(p.hooks for p in programs):
        found.add("hooks")
    return tuple(sorted(found))


def make_plan(scene: Scene) -> RenderPlan:
    meshes: list[MeshPlan] = []
    textures: list[TexturePlan] = []
    programs: list[ProgramPlan] = []
    draws: list[DrawPlan] = []

    def index(items: list, item: object) -> int:  # shared entries: one resource for equal plans
        if item not in items:
            items.append(item)
        return items.index(item)

    for i, obj in enumerate(scene.objects):
        mesh = MeshPlan(shape=obj.shape, params=obj.params, file=str(obj.file) if obj.file else None)
        tex = obj.material.texture
        texture = None
        if tex is not None:
            texture = index(textures, TexturePlan(
                image=str(tex.image) if tex.image else None, procedural=tex.procedural, params=tex.params, where=f"objects[{i}].material.texture", filter=tex.filter,
                wrap=tex.wrap, mipmaps=tex.filter in MIP_FILTERS,
                anisotropy=tex.anisotropy if tex.filter == "gl_anisotropic" else 1.0,
                prefiltered=PREFILTERED.get(tex.filter),
                builder=PREFILTER_BUILDERS if tex.filter in PREFILTERED else None))
        draws.append(DrawPlan(object=i, mesh=index(meshes, mesh), program=index(programs, _program(obj)),
                              texture=texture))
    return RenderPlan(
        scene=str(Path(scene.path)), size=scene.size, features=_features(scene, textures, programs),
        meshes=tuple(meshes), textures=tuple(textures), programs=tuple(programs), draws=tuple(draws),
        passes=("surfaces", "readback"),
    )
