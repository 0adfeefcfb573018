// Alternative correct 02_reconstruction hooks (tests only), at the edges of what the contracts allow: the
// positive modulo taken at the texel's centre (i + ½, then truncated: immune to the rounding of the float
// modulo; i brought near [0, n) in int first, for |i| past 2²⁴), clamp as max(min()), nearest clamped in float before the index is wrapped, the blend's weights by
// fract and its mix written out, Hermite's polynomial in another order.

ivec2 wrap_texel(ivec2 i, ivec2 n, int mode) {
    if (mode == WRAP_CLAMP) return max(min(i, n - 1), ivec2(0));
    ivec2 r = i - n * ivec2(floor(vec2(i) / vec2(n)));  // past 2²⁴ vec2(i) rounds: bring i near [0, n) first
    return ivec2(mod(vec2(r) + 0.5, vec2(n)));
}

vec4 sample_nearest(sampler2D tex, vec2 st, int wrap) {
    ivec2 n = textureSize(tex, 0);
    vec2 f = floor(st * vec2(n));
    if (wrap == WRAP_CLAMP) f = clamp(f, vec2(0.0), vec2(n - 1));
    return texelFetch(tex, wrap_texel(ivec2(f), n, wrap), 0);
}

vec4 blend_texels(sampler2D tex, vec2 st, int wrap, bool hermite) {
    ivec2 n = textureSize(tex, 0);
    vec2 u = st * vec2(n) - 0.5;
    vec2 a = fract(u);
    ivec2 i = ivec2(floor(u));
    if (hermite) a = a * a * a * -2.0 + a * a * 3.0;
    vec4 c00 = texelFetch(tex, wrap_texel(i, n, wrap), 0);
    vec4 c10 = texelFetch(tex, wrap_texel(i + ivec2(1, 0), n, wrap), 0);
    vec4 c01 = texelFetch(tex, wrap_texel(i + ivec2(0, 1), n, wrap), 0);
    vec4 c11 = texelFetch(tex, wrap_texel(i + ivec2(1, 1), n, wrap), 0);
    vec4 bottom = c00 + (c10 - c00) * a.x;
    vec4 top = c01 + (c11 - c01) * a.x;
    return bottom + (top - bottom) * a.y;
}

vec4 sample_bilinear(sampler2D tex, vec2 st, int wrap) {
    return blend_texels(tex, st, wrap, false);
}

vec4 sample_hermite(sampler2D tex, vec2 st, int wrap) {
    return blend_texels(tex, st, wrap, true);
}
