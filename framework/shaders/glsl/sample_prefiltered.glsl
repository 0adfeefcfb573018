// Prefiltered sampling by the 03_prefiltering hooks: u_texture is what prefilter.py built, uploaded by
// framework/gpu/prefiltered.py: the mip pyramid (its levels) or the RIP map's atlas; the summed-area table is
// u_sat_lo / u_sat_hi instead (64-bit integers: their low and high 32-bit words, units 0 and 1). The pyramid and
// the atlas are read by GL's own LINEAR (prefilter_support.glsl), with the sampler the renderer binds on unit 0
// (framework/gpu/prefiltered.py's SAMPLERS: the pyramid LINEAR_MIPMAP_NEAREST and REPEAT, the atlas LINEAR).
// st's derivatives come from dFdx/dFdy here, in uniform control flow (texgl_sample is called unconditionally).
#include "hooks/prefilter.glsl"
uniform sampler2D u_texture;
uniform vec2 u_repeat;
uniform ivec2 u_base_size;     // level 0's size in texels (the image's)
uniform float u_max_level;     // the pyramid's last level
uniform float u_lod_bias;
uniform usampler2D u_sat_lo, u_sat_hi;
uniform vec4 u_sat_scale;      // build_sat's scale: table units per unit of the image
uniform bool u_prefilter_todo; // prefilter.py's builder is still a stub: render the sentinel

vec4 texgl_sample(vec2 uv) {
    vec2 duv_dx, duv_dy;
#ifdef TEXGL_SEAMLESS
    seamless_gradients(uv, duv_dx, duv_dy);
#else
    duv_dx = dFdx(uv);
    duv_dy = dFdy(uv);
#endif
    if (u_prefilter_todo) texgl_not_implemented = true;
    vec2 st = uv * u_repeat;
    vec2 dx = duv_dx * u_repeat, dy = duv_dy * u_repeat;
#if defined(TEXGL_FILTER_MIP_NEAREST)
    return sample_mip_nearest(u_texture, st, mip_level(dx, dy, vec2(u_base_size), u_lod_bias, u_max_level), TEXGL_WRAP);
#elif defined(TEXGL_FILTER_TRILINEAR)
    return sample_trilinear(u_texture, st, mip_level(dx, dy, vec2(u_base_size), u_lod_bias, u_max_level), TEXGL_WRAP);
#elif defined(TEXGL_FILTER_RIP)
    return sample_rip(u_texture, u_base_size, st, dx, dy, TEXGL_WRAP);
#else
    return sample_sat(u_sat_lo, u_sat_hi, u_sat_scale, st, dx, dy, TEXGL_WRAP);
#endif
}
