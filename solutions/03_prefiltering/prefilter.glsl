// 03_prefiltering: sampling the prefiltered textures you built in prefilter.py (slides "MIP mapping",
// "RIP map", "Table de sommation"), as GL's sampler does it (OpenGL 4.6 §8.14).
//
// st are texture coordinates (the texture covers [0, 1]²); in texels u = s·w, v = t·h. The framework gives
// each hook st's screen-space derivatives dst_dx = (∂s/∂x, ∂t/∂x) and dst_dy = (∂s/∂y, ∂t/∂y), from dFdx and
// dFdy; your hooks must not call dFdx/dFdy themselves (except seamless_gradients).
// Framework-provided (prefilter_support.glsl): texgl_bilinear_level, texgl_rip_count, texgl_rip_rect,
// texgl_bilinear_rect, texgl_int64_to_float; from hook_support.glsl: WRAP_REPEAT, WRAP_CLAMP, TEXGL_TODO.
#include "prefilter_support.glsl"

// Level of detail (§8.14.1): with u_x = ∂u/∂x = w·∂s/∂x and so on, the scale factor is
//   ρ = max(√(u_x² + v_x²), √(u_y² + v_y²))      (texels per pixel, along the worse screen axis)
//   λ = log2 ρ + bias, clamped to [0, max_level]  (λ ≤ 0: magnification, level 0)
// Pitfalls: log2(ρ²) = 2·log2 ρ; zero derivatives give log2 0 = −∞ and infinite ones +∞: clamp them;
// NaN derivatives must still give a finite λ (take max_level: the footprint is unknown, blur rather than alias);
// test them first: GLSL's max() and clamp() may silently drop a NaN operand (llvmpipe does), so a NaN never
// reaches a later isnan().
float mip_level(vec2 dst_dx, vec2 dst_dy, vec2 size, float bias, float max_level) {
    // BEGIN SOLUTION
    // TODO: derivatives in texels, ρ, λ = log2 ρ + bias, then NaN and the clamp.
    // STUB: return TEXGL_TODO(0.0);
    if (any(isnan(dst_dx)) || any(isnan(dst_dy))) return max_level;  // before max(): it may drop a NaN
    float rho = max(length(dst_dx * size), length(dst_dy * size));
    return clamp(log2(rho) + bias, 0.0, max_level);
    // END SOLUTION
}

// GL's LINEAR_MIPMAP_NEAREST: the nearest level d = ⌈λ + ½⌉ − 1 (0 when λ ≤ ½), clamped to the last level
// q = textureQueryLevels(pyramid) − 1, then bilinear inside level d (texgl_bilinear_level).
vec4 sample_mip_nearest(sampler2D pyramid, vec2 st, float lambda, int wrap) {
    // BEGIN SOLUTION
    // TODO: q, then d, then one bilinear lookup.
    // STUB: return TEXGL_TODO(vec4(0.0));
    float q = float(textureQueryLevels(pyramid) - 1);
    float l = clamp(lambda, 0.0, q);
    float d = l > 0.5 ? ceil(l + 0.5) - 1.0 : 0.0;
    return texgl_bilinear_level(pyramid, st, int(min(d, q)), wrap);
    // END SOLUTION
}

// GL's LINEAR_MIPMAP_LINEAR ("trilinear"): λ clamped to [0, q]; d1 = ⌊λ⌋, d2 = min(d1 + 1, q);
//   τ = (1 − frac λ)·τ1 + frac(λ)·τ2,   τk = bilinear inside level dk.
vec4 sample_trilinear(sampler2D pyramid, vec2 st, float lambda, int wrap) {
    // BEGIN SOLUTION
    // TODO: two levels, two bilinear lookups, one blend.
    // STUB: return TEXGL_TODO(vec4(0.0));
    float q = float(textureQueryLevels(pyramid) - 1);
    float l = clamp(lambda, 0.0, q);
    float d1 = floor(l);
    float d2 = min(d1 + 1.0, q);
    return mix(texgl_bilinear_level(pyramid, st, int(d1), wrap), texgl_bilinear_level(pyramid, st, int(d2), wrap),
               l - d1);
    // END SOLUTION
}

// RIP map: a level per axis, for axis-aligned footprints (a plane seen at a grazing angle along v):
//   λ_u = log2 max(|u_x|, |u_y|),  λ_v = log2 max(|v_x|, |v_y|), each clamped to [0, count − 1]
// (count = texgl_rip_count(size)), then bilinear in the four levels (⌊λ_u⌋ or +1, ⌊λ_v⌋ or +1) around
// (λ_u, λ_v), blended by frac λ_u and frac λ_v. `size` is level 0's size; texgl_rip_rect finds a level.
vec4 sample_rip(sampler2D atlas, ivec2 size, vec2 st, vec2 dst_dx, vec2 dst_dy, int wrap) {
    // BEGIN SOLUTION
    // TODO: λ_u and λ_v (NaN → the last level), the four levels, the blend.
    // STUB: return TEXGL_TODO(vec4(0.0));
    vec2 q = vec2(texgl_rip_count(size) - 1);
    // NaN tested on the derivatives themselves: max() may drop a NaN operand (llvmpipe does), so λ would not show it
    bool nan_u = isnan(dst_dx.x) || isnan(dst_dy.x), nan_v = isnan(dst_dx.y) || isnan(dst_dy.y);
    vec2 m = max(abs(dst_dx), abs(dst_dy)) * vec2(size);
    vec2 lambda = clamp(log2(m), vec2(0.0), q);
    lambda = vec2(nan_u ? q.x : lambda.x, nan_v ? q.y : lambda.y);
    ivec2 d1 = ivec2(floor(lambda));
    ivec2 d2 = min(d1 + 1, ivec2(q));
    vec2 f = lambda - vec2(d1);
    vec4 c11 = texgl_bilinear_rect(atlas, texgl_rip_rect(size, d1.x, d1.y), st, wrap);
    vec4 c21 = texgl_bilinear_rect(atlas, texgl_rip_rect(size, d2.x, d1.y), st, wrap);
    vec4 c12 = texgl_bilinear_rect(atlas, texgl_rip_rect(size, d1.x, d2.y), st, wrap);
    vec4 c22 = texgl_bilinear_rect(atlas, texgl_rip_rect(size, d2.x, d2.y), st, wrap);
    return mix(mix(c11, c21, f.x), mix(c12, c22, f.x), f.y);
    // END SOLUTION
}

// The slides' lookup in a summed-area table: the average of the texels [x0, x1) × [y0, y1), lo = (x0, y0),
// hi = (x1, y1), 0 ≤ x0 < x1 ≤ w, 0 ≤ y0 < y1 ≤ h. The table (prefilter.py's build_sat) is (w+1) × (h+1) texels
// of 64-bit integers: texel (x, y) holds the sum of the quantised texels x' < x, y' < y, modulo 2⁶⁴; sat_lo has
// their low 32 bits, sat_hi their high 32 bits (two's complement: a negative sum has its top bit set). Then
//   C = (C_dh − C_db − C_gh + C_gb) / aire du rectangle / scale
// (d/g: droite/gauche = x1/x0, h/b: haut/bas = y1/y0), the four-corner sum done EXACTLY in 64-bit integers:
// add or subtract the low words with uaddCarry / usubBorrow, then the high words with the carry or borrow.
// Overflow is harmless: the result is right modulo 2⁶⁴, and build_sat's scale makes every box sum fit.
// Only then convert to float, with texgl_int64_to_float (prefilter_support.glsl: not float(hi)·2³² + float(lo)).
vec4 sat_box(usampler2D sat_lo, usampler2D sat_hi, vec4 scale, ivec2 lo, ivec2 hi) {
    // BEGIN SOLUTION
    // TODO: the four corners' words (texelFetch, level 0); (C_dh + C_gb) − (C_db + C_gh) in 64 bits, low words
    // TODO: first (their carry or borrow goes into the high words); texgl_int64_to_float; / scale / the area.
    // STUB: return TEXGL_TODO(vec4(0.0));
    ivec2 dh = hi, db = ivec2(hi.x, lo.y), gh = ivec2(lo.x, hi.y), gb = lo;
    uvec4 carry1, carry2, borrow;
    uvec4 lo1 = uaddCarry(texelFetch(sat_lo, dh, 0), texelFetch(sat_lo, gb, 0), carry1);
    uvec4 hi1 = texelFetch(sat_hi, dh, 0) + texelFetch(sat_hi, gb, 0) + carry1;
    uvec4 lo2 = uaddCarry(texelFetch(sat_lo, db, 0), texelFetch(sat_lo, gh, 0), carry2);
    uvec4 hi2 = texelFetch(sat_hi, db, 0) + texelFetch(sat_hi, gh, 0) + carry2;
    uvec4 lo_sum = usubBorrow(lo1, lo2, borrow);
    uvec4 hi_sum = hi1 - hi2 - borrow;
    return texgl_int64_to_float(hi_sum, lo_sum) / scale / float((hi.x - lo.x) * (hi.y - lo.y));
    // END SOLUTION
}

// Box filter over the footprint's rectangle ("filtre de forme rectangulaire", axis-aligned): centre c = st·size,
// half-sizes h = (|u_x| + |u_y|, |v_x| + |v_y|) / 2 in texels, at most half the texture; corners snapped to
// texel edges: lo = ⌊c − h + ½⌋, hi = ⌊c + h + ½⌋ kept in [lo + 1, lo + size] (at least one texel: at
// magnification the box filter is nearest). Edges: WRAP_CLAMP keeps the part inside the texture (at least one
// texel); WRAP_REPEAT moves lo into [0, size) and splits the box where it crosses the right or top edge, into up
// to four boxes, each weighted by its area. size = textureSize(sat_lo, 0) − 1. Returns the average.
vec4 sample_sat(usampler2D sat_lo, usampler2D sat_hi, vec4 scale, vec2 st, vec2 dst_dx, vec2 dst_dy, int wrap) {
    // BEGIN SOLUTION
    // TODO: the rectangle; the clamp case; the repeat case with its split.
    // STUB: return TEXGL_TODO(vec4(0.0));
    ivec2 n = textureSize(sat_lo, 0) - 1;
    vec2 size = vec2(n);
    // Wrap (or bound) st first: far out, c ± h collapse to one float and the box to zero texels (NaN), and
    // ivec2 of a huge float is undefined. Clamp: past [−1, 2]·size the box is the edge texel already (h ≤ size/2).
    vec2 c = (wrap == WRAP_REPEAT ? fract(st) : clamp(st, -1.0, 2.0)) * size;
    vec2 h = 0.5 * (abs(dst_dx) + abs(dst_dy)) * size;
    h = vec2(isnan(h.x) ? 0.0 : h.x, isnan(h.y) ? 0.0 : h.y);
    h = min(h, 0.5 * size);
    vec2 lo_f = floor(c - h + 0.5);
    vec2 hi_f = clamp(floor(c + h + 0.5), lo_f + 1.0, lo_f + size);
    if (wrap == WRAP_CLAMP) {
        ivec2 lo = clamp(ivec2(lo_f), ivec2(0), n - 1);
        ivec2 hi = clamp(ivec2(hi_f), lo + 1, n);
        return sat_box(sat_lo, sat_hi, scale, lo, hi);
    }
    ivec2 len = ivec2(hi_f - lo_f);
    ivec2 lo = ivec2(mod(lo_f, size));
    ivec2 hi = min(lo + len, n);          // the part before the edge: [lo, hi)
    ivec2 rest = lo + len - hi;           // what wraps around: [0, rest)
    vec4 sum = sat_box(sat_lo, sat_hi, scale, lo, hi) * float((hi.x - lo.x) * (hi.y - lo.y));
    if (rest.x > 0)
        sum += sat_box(sat_lo, sat_hi, scale, ivec2(0, lo.y), ivec2(rest.x, hi.y)) * float(rest.x * (hi.y - lo.y));
    if (rest.y > 0)
        sum += sat_box(sat_lo, sat_hi, scale, ivec2(lo.x, 0), ivec2(hi.x, rest.y)) * float((hi.x - lo.x) * rest.y);
    if (rest.x > 0 && rest.y > 0) sum += sat_box(sat_lo, sat_hi, scale, ivec2(0), rest) * float(rest.x * rest.y);
    return sum / float(len.x * len.y);
    // END SOLUTION
}

// The seam (01_mapping's cylinder, per fragment): u jumps from 1 back to 0 between two neighbouring pixels,
// so dFdx(u) ≈ ±1 there: the footprint seems to cover the whole texture and the coarsest level shows as a
// line. Tarini (2012): u1 = fract(u) and u2 = fract(u + ½) − ½ describe the same point, with their jumps
// half a turn apart; take the derivatives of the one whose fwidth is smaller. v as it is.
// Called by the framework in uniform control flow, when the scene's texture has derivatives = "tarini".
void seamless_gradients(vec2 uv, out vec2 duv_dx, out vec2 duv_dy) {
    // BEGIN SOLUTION
    // TODO: the two u's, their dFdx and dFdy, pick by fwidth; v's derivatives as they are.
    // STUB: duv_dx = dFdx(uv); duv_dy = dFdy(uv); texgl_not_implemented = true;
    float u1 = fract(uv.x);
    float u2 = fract(uv.x + 0.5) - 0.5;
    vec2 d1 = vec2(dFdx(u1), dFdy(u1));
    vec2 d2 = vec2(dFdx(u2), dFdy(u2));
    vec2 du = fwidth(u1) <= fwidth(u2) ? d1 : d2;
    vec2 dv = vec2(dFdx(uv.y), dFdy(uv.y));
    duv_dx = vec2(du.x, dv.x);
    duv_dy = vec2(du.y, dv.y);
    // END SOLUTION
}
