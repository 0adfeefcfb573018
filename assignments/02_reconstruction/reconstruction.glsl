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
    // TODO: both modes; integer % is undefined for negative operands in GLSL.
    return TEXGL_TODO(ivec2(0));
}

// Nearest (GL_NEAREST): the texel that contains (u, v): (⌊u⌋, ⌊v⌋), wrapped.
vec4 sample_nearest(sampler2D tex, vec2 st, int wrap) {
    // TODO: n = textureSize(tex, 0); the texel containing st·n; texelFetch it (level 0).
    return TEXGL_TODO(vec4(0.0));
}

// The four texels around st and the weights between them: i0 = ⌊u − ½⌋, α = frac(u − ½) (and j0, β).
// Shared by bilinear and Hermite, which differ only in what they do to α and β.
vec4 blend_texels(sampler2D tex, vec2 st, int wrap, bool hermite) {
    // TODO: the four texels c_ij, c_(i+1)j, c_i(j+1), c_(i+1)(j+1), wrapped; weights (1 − α)(1 − β), ...
    return TEXGL_TODO(vec4(0.0));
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
