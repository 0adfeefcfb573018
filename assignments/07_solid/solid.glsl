// 07_solid: solid textures (slides "Textures 3D (solid textures)"): the colour is a function of the point of
// the object itself, not of a 2D map, so the surface looks carved from the material (marble, wood) instead of
// papered. The framework gives the noise, texgl_noise(p) (Perlin's improved noise: about [−1, 1], zero at integer
// points, period 256), and the scene's parameters (solid_support.glsl); you write the rest.
#include "solid_support.glsl"

// The point the texture is evaluated at: the fragment's world position taken back to object space by the inverse
// of the model matrix (which takes object space to world space). Then the pattern moves with the object.
vec3 object_point(vec3 world_pos, mat4 model) {
    // TODO: M⁻¹ (x, y, z, 1): a position, so w = 1.
    return TEXGL_TODO(world_pos);
}

// Turbulence (Perlin 1985): Σ_k |noise(2^k p)| / 2^k over octaves k = 0, 1, …: each octave doubles the frequency
// and halves the amplitude; |·| folds the noise into creases. Octave k weighs w_k(octaves) = clamp(octaves − k, 0, 1)
// (1 for the whole octaves, frac(octaves) for the last: the sum changes continuously with octaves), at most
// TEXGL_MAX_OCTAVES. Frequency clamping: only the first `kept` octaves (0 ≤ kept ≤ octaves, weighted w_k(kept)) are
// evaluated; the rest of each octave's weight, w_k(octaves) − w_k(kept), takes the mean of |noise|,
// TEXGL_NOISE_ABS_MEAN, which is what an octave finer than the pixel averages to (0 would darken the far field).
float turbulence(vec3 p, float octaves, float kept) {
    // TODO: for each k < octaves: frequency and amplitude 2^k (exp2), weights w_k(kept) and w_k(octaves).
    return TEXGL_TODO(0.0);
}

// Frequency clamping (the standard filter for procedural textures): how many octaves the pixel can show (`kept`).
// w = max(|∂p/∂x|, |∂p/∂y|) is the pixel's size in object-space units; octave k has cells 2^−k wide and is kept
// while a cell spans at least two pixels (Nyquist), 2^−k ≥ 2w, that is for k < −log2 w. Return
// clamp(−log2 w, 0, octaves) (w = 0: every octave).
float octave_limit(vec3 dpdx, vec3 dpdy, float octaves) {
    // TODO: w from the two derivatives, then the clamped −log2 w.
    return TEXGL_TODO(octaves);
}

// Marble: stripes across x, bent by turbulence: ½ + ½ sin(frequency·x + amplitude·turbulence(p, octaves, kept)), in
// [0, 1].
float marble(vec3 p, float frequency, float amplitude, float octaves, float kept) {
    // TODO: the sine of the phase, remapped from [−1, 1] to [0, 1].
    return TEXGL_TODO(0.0);
}

// Wood: rings around the z axis, made wavy by turbulence: frac(rings·r + amplitude·turbulence(p, octaves, kept)),
// with r = √(x² + y²) the distance to the axis; in [0, 1).
float wood(vec3 p, float rings, float amplitude, float octaves, float kept) {
    // TODO: r, then the fractional part of the ring's phase.
    return TEXGL_TODO(0.0);
}

// A 3D table texture read trilinearly, as GL_LINEAR reads a 3D texture, with texelFetch: p in [0, 1]³ spans the
// n = textureSize(tex, 0) texels (n.x along x, n.y along y, n.z along z); in texels u = p·n − ½, texel i0 = ⌊u⌋
// and weight α = frac(u) along each axis; the 8 texels around u, each index wrapped (WRAP_REPEAT: i mod n;
// WRAP_CLAMP: clamped to [0, n − 1]), blended by the products of (1 − α) and α. Wrap p first (REPEAT: fract(p);
// CLAMP: clamp(p, −1, 2)), as GL does, so that far coordinates keep their fraction.
vec4 sample_volume(sampler3D tex, vec3 p, int wrap) {
    // TODO: n, u, i0 and α; then the 8 texels (texelFetch(tex, ivec3(i, j, k), 0)), wrapped, and their weights.
    return TEXGL_TODO(vec4(0.0));
}

// The material's colour at the object-space point p, whose screen derivatives are dpdx, dpdy (zero: unfiltered).
// Scale p (and its derivatives) by u_solid_scale; SOLID_VOLUME reads the volume at ½ + ½ q (its [0, 1]³ spans
// [−1, 1]³) with u_solid_wrap; the procedures blend u_solid_colour_a and _b by their value, with u_solid_octaves
// octaves of which octave_limit keeps `kept` (u_solid_frequency is marble's frequency and wood's rings).
vec3 solid_texture(vec3 p, vec3 dpdx, vec3 dpdy) {
    // TODO: the scaled point, the volume or the procedure with its clamped octaves, then the colour.
    return TEXGL_TODO(vec3(0.0));
}
