"""Which hooks a scene's render goes through, from its plan (framework/plan/): a render failure names them,
so the student knows where to look."""

from __future__ import annotations

from pathlib import Path

# The plan's features (framework/plan/ `_features`) → the hooks the shader pieces call for them.
FEATURE_HOOKS: dict[str, tuple[str, ...]] = {
    "mapping:cylinder": ("cylinder_uv",),
    "mapping:cylinder_atan": ("cylinder_uv_atan",),
    "mapping:sphere": ("sphere_uv",),
    "mapping:planar": ("planar_uv",),
    "filter:tiling": ("tile_index",),
    "filter:nearest": ("sample_nearest", "wrap_texel"),
    "filter:bilinear": ("sample_bilinear", "blend_texels", "wrap_texel"),
    "filter:hermite": ("sample_hermite", "blend_texels", "wrap_texel"),
    "filter:mip_nearest": ("mip_level", "sample_mip_nearest", "build_mip_pyramid"),
    "filter:trilinear": ("mip_level", "sample_trilinear", "build_mip_pyramid"),
    "filter:rip": ("sample_rip", "build_rip_map"),
    "filter:sat": ("sample_sat", "sat_box", "build_sat"),
    # 07_solid: every solid texture goes through object_point and solid_texture, then its procedure or the volume
    "solid:turbulence": ("object_point", "solid_texture", "octave_limit", "turbulence"),
    "solid:marble": ("object_point", "solid_texture", "octave_limit", "marble", "turbulence"),
    "solid:wood": ("object_point", "solid_texture", "octave_limit", "wood", "turbulence"),
    "solid:volume": ("object_point", "solid_texture", "sample_volume"),
}
SEAMLESS = ("TEXGL_SEAMLESS", "seamless_gradients")  # a define rather than a feature


def scene_hooks(scene: Path) -> list[str]:
    """The hooks `scene` renders through, in the order of its features (empty when the scene uses none)."""
    from framework.features import plan_scene
    from framework.scene import load_scene

    plan = plan_scene(load_scene(scene))
    found = [h for f in plan.features for h in FEATURE_HOOKS.get(f, ())]
    if any(name == SEAMLESS[0] for p in plan.programs for name, _ in p.defines):
        found.append(SEAMLESS[1])
    return list(dict.fromkeys(found))


def uses_text(scene: Path) -> str:
    """'the scene renders through sphere_uv' (or '' when it uses no hook, or its plan cannot be made)."""
    from framework.errors import TexglError

    try:
        hooks = scene_hooks(scene)
    except TexglError:  # a broken scene is reported by the render itself; this line is only a help
        return ""
    return f"the scene renders through {', '.join(hooks)}" if hooks else ""
