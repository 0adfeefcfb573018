// Alternative correct 02_reconstruction hooks (tests only): the positive modulo as i − n·⌊i/n⌋ in float, twice
// (past 2²⁴ float(i) and the quotient round: the first pass leaves |r| ≤ 128 + 3n, which the second makes exact),
// nested mix, Hermite written out.

ivec2 wrap_texel(ivec2 i, ivec2 n, int mode) {
    if (mode == WRAP_CLAMP) return clamp(i, ivec2(0), n - 1);
    vec2 fi = vec2(i), fn = vec2(n);
    ivec2 r = i - n * ivec2(floor(fi / fn));  // int arithmetic wraps: exact up to a few n past 2²⁴
    r -= n * ivec2(floor(vec2(r) / fn));
    // a division rounded up to an integer leaves r = −n or n: fold it back
    return r + n * ivec2(lessThan(r, ivec2(0))) - n * ivec2(greaterThanEqual(r, n));
}

vec4 sample_nearest(sampler2D tex, vec2 st, int wrap) {
    ivec2 n = textureSize(tex, 0);
    return texelFetch(tex, wrap_texel(ivec2(floor(st * vec2(n))), n, wrap), 0);
}

vec4 four(sampler2D tex, vec2 st, int wrap, bool ease) {
    ivec2 n = textureSize(tex, 0);
    vec2 u = st * vec2(n) - 0.5;
    vec2 a = u - floor(u);
    if (ease) a = 3.0 * a * a - 2.0 * a * a * a;
    ivec2 i = ivec2(floor(u));
    vec4 bottom = mix(texelFetch(tex, wrap_texel(i, n, wrap), 0), texelFetch(tex, wrap_texel(i + ivec2(1, 0), n, wrap), 0), a.x);
    vec4 top = mix(texelFetch(tex, wrap_texel(i + ivec2(0, 1), n, wrap), 0), texelFetch(tex, wrap_texel(i + ivec2(1, 1), n, wrap), 0), a.x);
    return mix(bottom, top, a.y);
}

vec4 sample_bilinear(sampler2D tex, vec2 st, int wrap) { return four(tex, st, wrap, false); }
vec4 sample_hermite(sampler2D tex, vec2 st, int wrap) { return four(tex, st, wrap, true); }
