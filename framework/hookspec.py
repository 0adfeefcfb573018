"""Every hook's contract in one table: its assignment and file, and how a probe calls it.

A GLSL hook is probed by `framework.probe.Prober` with `call`, in which `texgl_arg(k)` is the k-th argument
array (a vec4 per input) and `u_probe_texture` the probe's texture. The autograder, the project's tests and
the benchmarks all read this table, so a hook is described once.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class HookSpec:
    name: str
    assignment: str
    file: str  # within the assignment's folder
    call: str  # GLSL expression for probe_main.glsl
    args: tuple[str, ...]  # argument meanings, in order (for messages)
    returns: str
    width: int  # components of the result that matter

    @property
    def hook(self) -> str:
        """"assignment/file", as plans and resolvers name it."""
        return f"{self.assignment}/{self.file}"


def _spec(name, assignment, file, call, args, returns, width) -> HookSpec:
    return HookSpec(name, assignment, file, call, tuple(args), returns, width)


_SAMPLE = "(u_probe_texture, texgl_arg(0).xy, int(texgl_arg(1).x))"
HOOKS: dict[str, HookSpec] = {s.name: s for s in [
    _spec("cylinder_uv", "01_mapping", "mapping.glsl", "cylinder_uv(texgl_arg(0).xyz)", ["p"], "vec2", 2),
    _spec("cylinder_uv_atan", "01_mapping", "mapping.glsl", "cylinder_uv_atan(texgl_arg(0).xyz)", ["p"], "vec2", 2),
    _spec("sphere_uv", "01_mapping", "mapping.glsl", "sphere_uv(texgl_arg(0).xyz)", ["p"], "vec2", 2),
    _spec("planar_uv", "01_mapping", "mapping.glsl", "planar_uv(texgl_arg(0).xyz)", ["p"], "vec2", 2),
    _spec("tile_index", "01_mapping", "mapping.glsl",
          "tile_index(texgl_arg(0).xy, texgl_arg(1).xy, ivec2(texgl_arg(2).xy))", ["uv", "s", "n"], "ivec2", 2),
    _spec("wrap_texel", "02_reconstruction", "reconstruction.glsl",
          "wrap_texel(ivec2(texgl_arg(0).xy), ivec2(texgl_arg(1).xy), int(texgl_arg(2).x))",
          ["i", "n", "mode"], "ivec2", 2),
    _spec("sample_nearest", "02_reconstruction", "reconstruction.glsl", "sample_nearest" + _SAMPLE,
          ["st", "wrap"], "vec4", 4),
    _spec("sample_bilinear", "02_reconstruction", "reconstruction.glsl", "sample_bilinear" + _SAMPLE,
          ["st", "wrap"], "vec4", 4),
    _spec("sample_hermite", "02_reconstruction", "reconstruction.glsl", "sample_hermite" + _SAMPLE,
          ["st", "wrap"], "vec4", 4),
    # 03_prefiltering: u_probe_texture is the pyramid (with its levels) or the RIP atlas.
    _spec("mip_level", "03_prefiltering", "prefilter.glsl",
          "mip_level(texgl_arg(0).xy, texgl_arg(0).zw, texgl_arg(1).xy, texgl_arg(1).z, texgl_arg(1).w)",
          ["(dst_dx, dst_dy)", "(size, bias, max_level)"], "float", 1),
    _spec("sample_mip_nearest", "03_prefiltering", "prefilter.glsl",
          "sample_mip_nearest(u_probe_texture, texgl_arg(0).xy, texgl_arg(1).x, int(texgl_arg(2).x))",
          ["st", "lambda", "wrap"], "vec4", 4),
    _spec("sample_trilinear", "03_prefiltering", "prefilter.glsl",
          "sample_trilinear(u_probe_texture, texgl_arg(0).xy, texgl_arg(1).x, int(texgl_arg(2).x))",
          ["st", "lambda", "wrap"], "vec4", 4),
    _spec("sample_rip", "03_prefiltering", "prefilter.glsl",
          "sample_rip(u_probe_texture, ivec2(texgl_arg(2).yz), texgl_arg(0).xy, texgl_arg(1).xy, texgl_arg(1).zw,"
          " int(texgl_arg(2).x))", ["st", "(dst_dx, dst_dy)", "(wrap, level-0 size)"], "vec4", 4),
    # The summed-area table is an integer table (build_sat): u_probe_sat_lo / u_probe_sat_hi are its low and high
    # 32-bit words, bound by the prober when its `texture` is the (H+1, W+1, 4) uint64 table; scale is build_sat's.
    _spec("sat_box", "03_prefiltering", "prefilter.glsl",
          "sat_box(u_probe_sat_lo, u_probe_sat_hi, texgl_arg(1), ivec2(texgl_arg(0).xy), ivec2(texgl_arg(0).zw))",
          ["(lo, hi)", "scale"], "vec4", 4),
    # Out parameters: the call passes probe_main.glsl's texgl_ret0/1 and returns them. dFdx/dFdy inside a probe
    # difference the inputs of one 2×2 quad of the target (autograder.assignments.prefiltering.oracle.quad_inputs).
    _spec("seamless_gradients", "03_prefiltering", "prefilter.glsl",
          "(seamless_gradients(texgl_arg(0).xy, texgl_ret0.xy, texgl_ret1.xy), vec4(texgl_ret0.xy, texgl_ret1.xy))",
          ["uv"], "(duv_dx, duv_dy)", 4),
    _spec("sample_sat", "03_prefiltering", "prefilter.glsl",
          "sample_sat(u_probe_sat_lo, u_probe_sat_hi, texgl_arg(3), texgl_arg(0).xy, texgl_arg(1).xy,"
          " texgl_arg(1).zw, int(texgl_arg(2).x))", ["st", "(dst_dx, dst_dy)", "wrap", "scale"], "vec4", 4),
    # 04_bump: the bump normal (fragment stage) and the displacement (vertex stage; probed in a fragment stage).
    _spec("bump_normal", "04_bump", "bump.glsl",
          "bump_normal(texgl_arg(0).xyz, texgl_arg(1).xyz, texgl_arg(2).xyz, texgl_arg(3).x, texgl_arg(3).y)",
          ["N", "P_u", "P_v", "(d_u, d_v)"], "vec3", 3),
    _spec("displace", "04_bump", "displace.glsl", "displace(texgl_arg(0).xyz, texgl_arg(1).xyz, texgl_arg(2).x)",
          ["p", "n", "d"], "vec3", 3),
    # 07_solid: the model matrix goes up as its first three rows (an affine matrix's last row is 0 0 0 1); a volume
    # probe's texture is a (D, H, W, 4) array, bound as the sampler3D u_probe_volume. solid_texture reads the
    # scene's uniforms, so renders test it, not probes.
    _spec("object_point", "07_solid", "solid.glsl",
          "object_point(texgl_arg(0).xyz, transpose(mat4(texgl_arg(1), texgl_arg(2), texgl_arg(3), vec4(0, 0, 0, 1))))",
          ["world_pos", "model row 0", "model row 1", "model row 2"], "vec3", 3),
    _spec("turbulence", "07_solid", "solid.glsl", "turbulence(texgl_arg(0).xyz, texgl_arg(1).x, texgl_arg(1).y)",
          ["p", "(octaves, kept)"], "float", 1),
    _spec("octave_limit", "07_solid", "solid.glsl", "octave_limit(texgl_arg(0).xyz, texgl_arg(1).xyz, texgl_arg(2).x)",
          ["dpdx", "dpdy", "octaves"], "float", 1),
    _spec("marble", "07_solid", "solid.glsl",
          "marble(texgl_arg(0).xyz, texgl_arg(1).x, texgl_arg(1).y, texgl_arg(1).z, texgl_arg(1).w)",
          ["p", "(frequency, amplitude, octaves, kept)"], "float", 1),
    _spec("wood", "07_solid", "solid.glsl",
          "wood(texgl_arg(0).xyz, texgl_arg(1).x, texgl_arg(1).y, texgl_arg(1).z, texgl_arg(1).w)",
          ["p", "(rings, amplitude, octaves, kept)"], "float", 1),
    _spec("sample_volume", "07_solid", "solid.glsl", "sample_volume(u_probe_volume, texgl_arg(0).xyz, int(texgl_arg(1).x))",
          ["p", "wrap"], "vec4", 4),
    # 05_environment: u_probe_texture is the six faces' strip (environment_support.glsl) or the sphere map.
    _spec("reflect_dir", "05_environment", "environment.glsl", "reflect_dir(texgl_arg(0).xyz, texgl_arg(1).xyz)",
          ["I", "N"], "vec3", 3),
    _spec("cube_face_uv", "05_environment", "environment.glsl", "cube_face_uv(texgl_arg(0).xyz)", ["R"],
          "vec3 (face, s, t)", 3),
    _spec("sphere_map_uv", "05_environment", "environment.glsl", "sphere_map_uv(texgl_arg(0).xyz)", ["R"], "vec2", 2),
    _spec("sample_cube", "05_environment", "environment.glsl", "sample_cube(u_probe_texture, texgl_arg(0).xyz)",
          ["R"], "vec4", 4),
    _spec("sample_sphere_map", "05_environment", "environment.glsl",
          "sample_sphere_map(u_probe_texture, texgl_arg(0).xyz)", ["R"], "vec4", 4),
    # 06_antialiasing: u_probe_texture is a sample store (framework/features/antialiasing/store.py's layout).
    _spec("filter_weight", "06_antialiasing", "antialiasing.glsl",
          "filter_weight(texgl_arg(0).xy, texgl_arg(0).z, int(texgl_arg(0).w))", ["(d, radius, filter)"], "float", 1),
    _spec("resolve_pixel", "06_antialiasing", "antialiasing.glsl",
          "resolve_pixel(u_probe_texture, ivec2(texgl_arg(0).xy), texgl_arg(0).z, int(texgl_arg(0).w))",
          ["(pixel, radius, filter)"], "vec4", 4),
    _spec("adaptive_level", "06_antialiasing", "antialiasing.glsl",
          "adaptive_level(u_probe_texture, ivec2(texgl_arg(0).xy), int(texgl_arg(0).z), texgl_arg(1).x,"
          " int(texgl_arg(1).y))", ["(pixel, level)", "(threshold, max_level)"], "int", 1),
]}

# numpy hooks (run on the CPU by framework.gpu.prefiltered; tests call them directly): name → "assignment/file".
PYTHON_HOOKS: dict[str, str] = {
    "build_mip_pyramid": "03_prefiltering/prefilter.py",
    "build_rip_map": "03_prefiltering/prefilter.py",
    "build_sat": "03_prefiltering/prefilter.py",
    # 04_bump: the height image's two partial derivatives (the `precomputed` derivatives of a bump map)
    "height_gradients": "04_bump/bump.py",
    # 06_antialiasing: the sample patterns, (pixels, count, 2) positions in [0, 1)²
    "regular_pattern": "06_antialiasing/patterns.py",
    "jittered_pattern": "06_antialiasing/patterns.py",
    "random_pattern": "06_antialiasing/patterns.py",
}

WRAP_MODES = {"repeat": 0, "clamp": 1}  # hook_support.glsl's WRAP_REPEAT, WRAP_CLAMP
