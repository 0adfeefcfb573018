// 02_reconstruction: reading a texture between its texels (slides "Bilinéaire" and "Hermite"), by hand
// with texelFetch, as GL's sampler does it (OpenGL 4.6 §8.14.2).
//
// Texture coordinates st in [0, 1] cover the whole texture; in texel units u = s·w, v = t·h (w × h texels).
// Texel (i, j) covers [i, i+1] × [j, j+1]: its centre is at (i + ½, j + ½), half integers, as in GL.
// The slides' u' = u·s·n_x − ⌊u·s·n_x⌋ measures from the texel's corner; GL's bilinear weight measures from
// the centre: α = frac(u − ½). Here the tiling factor s is already in st.

// Wrap a texel index into the texture: WRAP_REPEAT, i mod n with a positive modulo (−1 → n − 1);
// WRAP_CLAMP (GL's CLAMP_TO_EDGE), i clamped to [0, n − 1].
ivec2 wrap_texel(ivec2 i, ivec2 n, int mode) {
    // BEGIN SOLUTION
    // TODO: both modes; integer % is undefined for negative operands in GLSL.
    // STUB: return TEXGL_TODO(ivec2(0));
    if (mode == WRAP_CLAMP) return clamp(i, ivec2(0), n - 1);
    // i ≥ 0 gives i mod n, and i = −1 − k (k ≥ 0, no overflow) gives n − 1 − (k mod n). Exact for every int (a
    // float mod is not, past 2²⁴) and without an integer division, which llvmpipe does one pixel at a time (the
    // bilinear filter's largest cost): the quotient estimated in floats (off by a few units for huge k), the
    // small remainder of that estimate estimated again, then one step either way. n: a texture size, 1 to 2²⁴.
    ivec2 k = max(i, -1 - i);
    vec2 size = vec2(n);
    ivec2 r = ivec2(uvec2(k) - uvec2(n) * uvec2(floor(vec2(k) / size)));  // k − n·q, exact (wraps) and small
    r -= n * ivec2(floor(vec2(r) / size));                                // now in [−n, 2n)
    r += n * (ivec2(lessThan(r, ivec2(0))) - ivec2(greaterThanEqual(r, n)));
    return ivec2(i.x < 0 ? n.x - 1 - r.x : r.x, i.y < 0 ? n.y - 1 - r.y : r.y);
    // END SOLUTION
}

// Nearest (GL_NEAREST): the texel that contains (u, v): (⌊u⌋, ⌊v⌋), wrapped.
vec4 sample_nearest(sampler2D tex, vec2 st, int wrap) {
    // BEGIN SOLUTION
    // TODO: n = textureSize(tex, 0); the texel containing st·n; texelFetch it (level 0).
    // STUB: return TEXGL_TODO(vec4(0.0));
    ivec2 n = textureSize(tex, 0);
    return texelFetch(tex, wrap_texel(ivec2(floor(st * vec2(n))), n, wrap), 0);
    // END SOLUTION
}

// The four texels around st and the weights between them: i0 = ⌊u − ½⌋, α = frac(u − ½) (and j0, β).
// Shared by bilinear and Hermite, which differ only in what they do to α and β.
vec4 blend_texels(sampler2D tex, vec2 st, int wrap, bool hermite) {
    // BEGIN SOLUTION
    // TODO: the four texels c_ij, c_(i+1)j, c_i(j+1), c_(i+1)(j+1), wrapped; weights (1 − α)(1 − β), ...
    // STUB: return TEXGL_TODO(vec4(0.0));
    ivec2 n = textureSize(tex, 0);
    // Wrap st before scaling, as GL does: st·n first would lose the fraction's bits as n grows. Clamp: outside
    // [−1, 2] all four texels are edge texels already (and ivec2 of a huge float is undefined).
    st = wrap == WRAP_REPEAT ? fract(st) : clamp(st, -1.0, 2.0);
    vec2 u = st * vec2(n) - 0.5;
    vec2 corner = floor(u);
    vec2 a = u - corner;
    if (hermite) a = a * a * (3.0 - 2.0 * a);  // u'' = 3u'² − 2u'³
    ivec2 i = ivec2(corner);
    // Wrapped once per pixel, the two columns and two rows, not once per texel; st is wrapped already, so
    // REPEAT's i is in [−1, n − 1]: one step wraps it, without wrap_texel's general modulo. The final clamp only
    // keeps a NaN st's texels inside the texture.
    ivec2 lo = wrap == WRAP_REPEAT ? mix(i, n - 1, lessThan(i, ivec2(0))) : i;
    ivec2 hi = wrap == WRAP_REPEAT ? mix(i + 1, ivec2(0), greaterThanEqual(i + 1, n)) : i + 1;
    lo = clamp(lo, ivec2(0), n - 1);
    hi = clamp(hi, ivec2(0), n - 1);
    vec4 c00 = texelFetch(tex, lo, 0);
    vec4 c10 = texelFetch(tex, ivec2(hi.x, lo.y), 0);
    vec4 c01 = texelFetch(tex, ivec2(lo.x, hi.y), 0);
    vec4 c11 = texelFetch(tex, hi, 0);
    return mix(mix(c00, c10, a.x), mix(c01, c11, a.x), a.y);
    // END SOLUTION
}

// Bilinear (GL_LINEAR): c = (1−α)(1−β) c_ij + α(1−β) c_(i+1)j + (1−α)β c_i(j+1) + αβ c_(i+1)(j+1).
vec4 sample_bilinear(sampler2D tex, vec2 st, int wrap) {
    return blend_texels(tex, st, wrap, false);
}

// Hermite: the same four texels, with the weights eased by u'' = 3u'² − 2u'³ (and v''): the result is C¹
// across texel centres, with no visible diamond pattern, yet still exact at the centres.
vec4 sample_hermite(sampler2D tex, vec2 st, int wrap) {
    return blend_texels(tex, st, wrap, true);
}
