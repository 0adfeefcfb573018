// Alternative correct 02_reconstruction hooks (tests only): integer positive modulo, explicit bilinear
// weights as on the slide, Hermite by smoothstep.

ivec2 wrap_texel(ivec2 i, ivec2 n, int mode) {
    if (mode == WRAP_CLAMP) return min(max(i, ivec2(0)), n - ivec2(1));
    ivec2 r;
    for (int k = 0; k < 2; ++k) r[k] = i[k] >= 0 ? i[k] % n[k] : n[k] - 1 - (-i[k] - 1) % n[k];
    return r;
}

vec4 sample_nearest(sampler2D tex, vec2 st, int wrap) {
    ivec2 n = textureSize(tex, 0);
    vec2 u = st * vec2(n);
    return texelFetch(tex, wrap_texel(ivec2(floor(u.x), floor(u.y)), n, wrap), 0);
}

vec4 weights4(sampler2D tex, vec2 st, int wrap, vec2 w) {
    ivec2 n = textureSize(tex, 0);
    ivec2 i = ivec2(floor(st * vec2(n) - 0.5));
    vec4 cij = texelFetch(tex, wrap_texel(i, n, wrap), 0);
    vec4 ci1j = texelFetch(tex, wrap_texel(i + ivec2(1, 0), n, wrap), 0);
    vec4 cij1 = texelFetch(tex, wrap_texel(i + ivec2(0, 1), n, wrap), 0);
    vec4 ci1j1 = texelFetch(tex, wrap_texel(i + ivec2(1, 1), n, wrap), 0);
    return (1.0 - w.x) * (1.0 - w.y) * cij + w.x * (1.0 - w.y) * ci1j + (1.0 - w.x) * w.y * cij1 + w.x * w.y * ci1j1;
}

vec4 sample_bilinear(sampler2D tex, vec2 st, int wrap) {
    ivec2 n = textureSize(tex, 0);
    return weights4(tex, st, wrap, fract(st * vec2(n) - 0.5));
}

vec4 sample_hermite(sampler2D tex, vec2 st, int wrap) {
    ivec2 n = textureSize(tex, 0);
    return weights4(tex, st, wrap, smoothstep(0.0, 1.0, fract(st * vec2(n) - 0.5)));
}
