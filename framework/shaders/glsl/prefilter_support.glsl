// Framework-provided for 03_prefiltering (its hook file includes this): bilinear reading of one mip level
// and of one rectangle of the RIP map's atlas, so 03 does not depend on your 02_reconstruction hooks; the
// summed-area table's 64-bit integer → float conversion.
// Wrap: WRAP_REPEAT (positive modulo) or WRAP_CLAMP (CLAMP_TO_EDGE), per level, as GL does.

ivec2 texgl_wrap_index(ivec2 i, ivec2 n, int wrap) {
    if (wrap == WRAP_CLAMP) return clamp(i, ivec2(0), n - 1);
    return ivec2(mod(vec2(i), vec2(n)));
}

// GL's LINEAR inside mip level `level` of tex: texel centres at half integers, u = s·w_level − ½.
// The level's size is computed from level 0's: llvmpipe's textureSize(tex, level) with a level that differs
// between the pixels of one SIMD group (trilinear's ⌊λ⌋ near an integer) returns one pixel's answer for all.
vec4 texgl_bilinear_level(sampler2D tex, vec2 st, int level, int wrap) {
    ivec2 n = max(textureSize(tex, 0) >> level, ivec2(1));
    vec2 u = st * vec2(n) - 0.5;
    vec2 corner = floor(u);
    vec2 a = u - corner;
    ivec2 i = ivec2(corner);
    vec4 c00 = texelFetch(tex, texgl_wrap_index(i, n, wrap), level);
    vec4 c10 = texelFetch(tex, texgl_wrap_index(i + ivec2(1, 0), n, wrap), level);
    vec4 c01 = texelFetch(tex, texgl_wrap_index(i + ivec2(0, 1), n, wrap), level);
    vec4 c11 = texelFetch(tex, texgl_wrap_index(i + ivec2(1, 1), n, wrap), level);
    return mix(mix(c00, c10, a.x), mix(c01, c11, a.x), a.y);
}

// The RIP map's atlas (framework.gpu.prefiltered.rip_layout): level (i, j), u halved i times and v halved
// j times, is the rectangle at x = Σ_{k<i} max(1, w >> k), y = Σ_{k<j} max(1, h >> k), of size
// (max(1, w >> i), max(1, h >> j)), where (w, h) is level 0's size.
ivec2 texgl_rip_count(ivec2 size) { return findMSB(size) + 1; }  // levels per axis: ⌊log2 n⌋ + 1

ivec4 texgl_rip_rect(ivec2 size, int i, int j) {
    ivec2 offset = ivec2(0);
    for (int k = 0; k < i; ++k) offset.x += max(1, size.x >> k);
    for (int k = 0; k < j; ++k) offset.y += max(1, size.y >> k);
    return ivec4(offset, max(ivec2(1), size >> ivec2(i, j)));
}

// GL's LINEAR inside one rectangle (x, y, w, h) of an atlas, wrapping within the rectangle.
vec4 texgl_bilinear_rect(sampler2D atlas, ivec4 rect, vec2 st, int wrap) {
    ivec2 n = rect.zw;
    vec2 u = st * vec2(n) - 0.5;
    vec2 corner = floor(u);
    vec2 a = u - corner;
    ivec2 i = ivec2(corner);
    vec4 c00 = texelFetch(atlas, rect.xy + texgl_wrap_index(i, n, wrap), 0);
    vec4 c10 = texelFetch(atlas, rect.xy + texgl_wrap_index(i + ivec2(1, 0), n, wrap), 0);
    vec4 c01 = texelFetch(atlas, rect.xy + texgl_wrap_index(i + ivec2(0, 1), n, wrap), 0);
    vec4 c11 = texelFetch(atlas, rect.xy + texgl_wrap_index(i + ivec2(1, 1), n, wrap), 0);
    return mix(mix(c00, c10, a.x), mix(c01, c11, a.x), a.y);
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
