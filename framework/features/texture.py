"""The surface texture (01–03): where its coordinates come from (a mapping), how it is reconstructed and
prefiltered (a filter), and the image itself. Defines `TEXGL_ALBEDO`: albedo × the sampled texture."""

from __future__ import annotations

from typing import TYPE_CHECKING

from framework.features.base import Feature, Part
from framework.plan.types import TexturePlan
from framework.scene.schema import GL_FILTERS, MIP_FILTERS, PREFILTERED, Object, Scene

if TYPE_CHECKING:
    from framework.passes.frame import Binder, Frame
    from framework.plan.build import PlanBuilder
    from framework.plan.types import DrawPlan

# The hook file each hook-driven part includes, as "assignment/file" (framework.hooks resolves it).
MAPPING_HOOKS = "01_mapping/mapping.glsl"
RECONSTRUCTION_HOOKS = "02_reconstruction/reconstruction.glsl"
PREFILTER_HOOKS = "03_prefiltering/prefilter.glsl"
PREFILTER_BUILDERS = "03_prefiltering/prefilter.py"  # numpy hooks: build_mip_pyramid, build_rip_map, build_sat


def _texture_plan(obj: Object, index: int) -> TexturePlan:
    tex = obj.material.texture
    return TexturePlan(
        image=str(tex.image) if tex.image else None, procedural=tex.procedural, params=tex.params,
        where=f"objects[{index}].material.texture", filter=tex.filter, wrap=tex.wrap,
        mipmaps=tex.filter in MIP_FILTERS, anisotropy=tex.anisotropy if tex.filter == "gl_anisotropic" else 1.0,
        prefiltered=PREFILTERED.get(tex.filter), builder=PREFILTER_BUILDERS if tex.filter in PREFILTERED else None)


class SurfaceTexture(Feature):
    name = "texture"

    def draw(self, obj: Object, index: int, scene: Scene, plan: PlanBuilder) -> Part | None:
        tex = obj.material.texture
        if tex is None:
            return None
        part = Part(defines={"TEXGL_TEXTURE": "1"}, data=plan.texture(_texture_plan(obj, index)))
        if tex.mapping == "uv":
            part.pieces.append("mapping_uv.glsl")
        else:
            part.defines[f"TEXGL_MAPPING_{tex.mapping.upper()}"] = "1"
            part.pieces.append("mapping_hooks.glsl")
            part.hooks.append(MAPPING_HOOKS)
        if tex.filter in GL_FILTERS:
            if tex.lod_bias:
                part.defines["TEXGL_LOD_BIAS"] = "1"  # a variant of its own: an unbiased scene compiles as before
            part.pieces.append("sample_gl.glsl")
        elif tex.filter in PREFILTERED:
            part.defines[f"TEXGL_FILTER_{tex.filter.upper()}"] = "1"
            part.defines[f"TEXGL_WRAP_{tex.wrap.upper()}"] = "1"
            if tex.derivatives == "tarini":
                part.defines["TEXGL_SEAMLESS"] = "1"
            part.pieces.append("sample_prefiltered.glsl")
            part.hooks.append(PREFILTER_HOOKS)
        elif tex.filter == "tiling":
            part.pieces.append("sample_tiling.glsl")
            part.hooks.append(MAPPING_HOOKS)
        else:
            part.defines[f"TEXGL_FILTER_{tex.filter.upper()}"] = "1"
            part.defines[f"TEXGL_WRAP_{tex.wrap.upper()}"] = "1"
            part.pieces.append("sample_hooks.glsl")
            part.hooks.append(RECONSTRUCTION_HOOKS)
        part.pieces.append("texture_albedo.glsl")
        return part

    def names(self, scene: Scene, plan: PlanBuilder) -> set[str]:
        found = set()
        for obj in scene.objects:
            tex = obj.material.texture
            if tex is not None:
                found |= {f"mapping:{tex.mapping}", f"filter:{tex.filter}"}
        if any(d.texture is not None for d in plan.draws):
            found.add("texture")
        used = [plan.textures[d.texture] for d in plan.draws if d.texture is not None]
        if any(t.mipmaps for t in used):
            found.add("mipmaps")
        found |= {f"prefiltered:{t.prefiltered}" for t in used if t.prefiltered}
        return found

    def bind(self, frame: Frame, draw: DrawPlan, obj: Object, binder: Binder) -> None:
        if draw.texture is None:
            return
        tplan = frame.plan.textures[draw.texture]
        resources = frame.resources
        sampler = resources.sampler(tplan)
        if tplan.prefiltered:  # 03: what the student's numpy hook built (gpu/prefiltered.py says how it is read)
            pre = resources.prefiltered(tplan)
            binder.texture("u_texture", pre.texture, sampler)
            if pre.texture_hi is not None:  # the summed-area table: low words, then high words
                binder.set(u_sat_lo=binder.uniforms["u_texture"])
                binder.texture("u_sat_hi", pre.texture_hi, sampler)
            binder.set(u_base_size=pre.base_size, u_max_level=float(pre.max_level), u_sat_scale=pre.scale,
                       u_prefilter_todo=pre.todo)
        else:
            binder.texture("u_texture", resources.texture(tplan), sampler)
        tex = obj.material.texture
        binder.set(u_repeat=tex.repeat, u_lod_bias=tex.lod_bias)
