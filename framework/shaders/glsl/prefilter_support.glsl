// Framework-provided for 03_prefiltering (its hook file includes this): GL's own bilinear reading of one mip
// level and of one rectangle of the RIP map's atlas, so 03 does not depend on your 02_reconstruction hooks (nor
// shows its answer); the summed-area table's 64-bit integer → float conversion.
// Wrap: WRAP_REPEAT or WRAP_CLAMP (CLAMP_TO_EDGE), per level, as GL does.

// GL's LINEAR inside mip level `level` of tex, by GL's sampler (OpenGL 4.6 §8.14). The pyramid is sampled with
// LINEAR_MIPMAP_NEAREST and REPEAT (framework/gpu/prefiltered.py's SAMPLERS; the renderer binds it and the probes
// set it). textureLod at λ = level, an integer k: §8.14 takes λ ≤ c = 0 as magnification (LINEAR on level 0), and
// §8.14.3 picks, for LINEAR_MIPMAP_NEAREST, d = ⌈k + ½⌉ − 1 = k, then LINEAR within level k alone (§8.14.2):
// exactly the one-level bilinear, no blend with a neighbouring level.
// One sampler serves both wraps (wrap is a per-call argument; a probe mixes both in one draw). CLAMP_TO_EDGE on
// the REPEAT sampler: st clamped to [½/n_k, 1 − ½/n_k], n_k the level's size. There u = s·n_k − ½ ∈ [0, n_k − 1],
// so §8.14.2's weights are 0 on every texel outside [0, n_k − 1] (the wrapped neighbour): CLAMP_TO_EDGE's result
// (Table 8.20, clamp(i, 0, n − 1)), to float rounding of the coordinate (≤ 1e-6 of a texel's difference).
// REPEAT: st wrapped first (fract, exact), since llvmpipe's sampler computes s·n_k − ½ before wrapping and so loses
// |s|·n_k·2⁻²⁴ texel (issue 12: 0.57 of the image's range at |st| ≈ 5e5 on 64×32, 2.3e-6 now); the REPEAT sampler
// reads the same texels at fract(s) as at s, and textureLod at an explicit level takes no derivatives of st.
// The level's size is computed from level 0's: llvmpipe's textureSize(tex, level) with a level that differs
// between the pixels of one SIMD group (trilinear's ⌊λ⌋ near an integer) returns one pixel's answer for all.
vec4 texgl_bilinear_level(sampler2D tex, vec2 st, int level, int wrap) {
    vec2 n = vec2(max(textureSize(tex, 0) >> level, ivec2(1)));
    vec2 half_texel = 0.5 / n;
    st = wrap == WRAP_CLAMP ? clamp(st, half_texel, 1.0 - half_texel) : fract(st);
    return textureLod(tex, st, float(level));
}

// The RIP map's atlas (framework.gpu.prefiltered.rip_layout): level (i, j), u halved i times and v halved
// j times, is the rectangle at x = Σ_{k<i} (max(1, w >> k) + 2) + 1, y = Σ_{k<j} (max(1, h >> k) + 2) + 1, of size
// (max(1, w >> i), max(1, h >> j)), where (w, h) is level 0's size. Around each rectangle a gutter one texel wide
// holds the texels REPEAT wraps to: the opposite column, row and corner (rip_atlas).
ivec2 texgl_rip_count(ivec2 size) { return findMSB(size) + 1; }  // levels per axis: ⌊log2 n⌋ + 1

ivec4 texgl_rip_rect(ivec2 size, int i, int j) {
    ivec2 offset = ivec2(1);
    for (int k = 0; k < i; ++k) offset.x += max(1, size.x >> k) + 2;
    for (int k = 0; k < j; ++k) offset.y += max(1, size.y >> k) + 2;
    return ivec4(offset, max(ivec2(1), size >> ivec2(i, j)));
}

// GL's LINEAR inside one rectangle (x, y, w, h) of the atlas, wrapping within the rectangle, by GL's sampler: the
// atlas is sampled with LINEAR at level 0 (it has one level; SAMPLERS in framework/gpu/prefiltered.py), u in
// texels of the rectangle. GL's bilinear at u reads the texels ⌊u − ½⌋ and ⌊u − ½⌋ + 1 (OpenGL 4.6 §8.14.2).
// WRAP_CLAMP: u kept within the rectangle's texel centres [½, n − ½]: there the weights are 0 on every texel
// outside the rectangle, which is CLAMP_TO_EDGE within it. WRAP_REPEAT: the coordinate itself wrapped,
// u = fract(s)·n ∈ [0, n] (REPEAT's i mod n); within ½ texel of the edge GL reads texel −1 or n, the gutter,
// which holds texel n − 1 or 0: REPEAT within the rectangle, with one lookup. Error: the float rounding of the
// atlas coordinate (a weight ~1e-6 misplaced), as GL's own; fract(s) loses s's low bits for large |s| as GL's
// REPEAT does.
vec4 texgl_bilinear_rect(sampler2D atlas, ivec4 rect, vec2 st, int wrap) {
    vec2 n = vec2(rect.zw);
    vec2 u = wrap == WRAP_CLAMP ? clamp(st * n, vec2(0.5), n - 0.5) : fract(st) * n;
    return textureLod(atlas, (vec2(rect.xy) + u) / vec2(textureSize(atlas, 0)), 0.0);
}

// A signed 64-bit integer, two's complement, held as its high and low 32-bit words → the nearest float, to within
// 3 ulps (float(hi) and float(lo) each round once, their sum once; all three terms ≥ 0, so nothing cancels).
// Not float(int(hi)) · 2³² + float(lo): for a small negative number, hi = 0xFFFFFFFF (−1) and lo ≈ 2³², two large
// nearly equal terms whose difference float32 loses (the summed-area table's own pitfall). Take |value| first.
vec4 texgl_int64_to_float(uvec4 hi, uvec4 lo) {
    bvec4 negative = greaterThanEqual(hi, uvec4(0x80000000u));
    uvec4 carry;
    uvec4 neg_lo = uaddCarry(~lo, uvec4(1u), carry);  // −value = ~value + 1, carried into the high word
    uvec4 neg_hi = ~hi + carry;
    lo = mix(lo, neg_lo, negative);
    hi = mix(hi, neg_hi, negative);
    vec4 magnitude = vec4(hi) * 4294967296.0 + vec4(lo);
    return mix(magnitude, -magnitude, negative);
}
