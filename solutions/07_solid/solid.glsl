// 07_solid: solid textures (slides "Textures 3D (solid textures)"): the colour is a function of the point of
// the object itself, not of a 2D map, so the surface looks carved from the material (marble, wood) instead of
// papered. The framework gives the noise, texgl_noise(p) (Perlin's improved noise: about [−1, 1], zero at integer
// points, period 256), and the scene's parameters (solid_support.glsl); you write the rest.
#include "solid_support.glsl"

// The point the texture is evaluated at: the fragment's world position taken back to object space by the inverse
// of the model matrix (which takes object space to world space). Then the pattern moves with the object.
vec3 object_point(vec3 world_pos, mat4 model) {
    // BEGIN SOLUTION
    // TODO: M⁻¹ (x, y, z, 1): a position, so w = 1.
    // STUB: return TEXGL_TODO(world_pos);
    return (inverse(model) * vec4(world_pos, 1.0)).xyz;
    // END SOLUTION
}

// Turbulence (Perlin 1985): Σ_k |noise(2^k p)| / 2^k over octaves k = 0, 1, …: each octave doubles the frequency
// and halves the amplitude; |·| folds the noise into creases. Octave k weighs w_k(octaves) = clamp(octaves − k, 0, 1)
// (1 for the whole octaves, frac(octaves) for the last: the sum changes continuously with octaves), at most
// TEXGL_MAX_OCTAVES. Frequency clamping: only the first `kept` octaves (0 ≤ kept ≤ octaves, weighted w_k(kept)) are
// evaluated; the rest of each octave's weight, w_k(octaves) − w_k(kept), takes the mean of |noise|,
// TEXGL_NOISE_ABS_MEAN, which is what an octave finer than the pixel averages to (0 would darken the far field).
float turbulence(vec3 p, float octaves, float kept) {
    // BEGIN SOLUTION
    // TODO: for each k < octaves: frequency and amplitude 2^k (exp2), weights w_k(kept) and w_k(octaves).
    // STUB: return TEXGL_TODO(0.0);
    float sum = 0.0;
    for (int k = 0; k < TEXGL_MAX_OCTAVES && float(k) < octaves; ++k) {
        float f = exp2(float(k));
        float near = clamp(kept - float(k), 0.0, 1.0);  // the part of octave k the pixel can show
        float far = clamp(octaves - float(k), 0.0, 1.0) - near;  // the part it averages away
        float n = near > 0.0 ? abs(texgl_noise(f * p)) : 0.0;
        sum += (near * n + far * TEXGL_NOISE_ABS_MEAN) / f;
    }
    return sum;
    // END SOLUTION
}

// Frequency clamping (the standard filter for procedural textures): how many octaves the pixel can show (`kept`).
// w = max(|∂p/∂x|, |∂p/∂y|) is the pixel's size in object-space units; octave k has cells 2^−k wide and is kept
// while a cell spans at least two pixels (Nyquist), 2^−k ≥ 2w, that is for k < −log2 w. Return
// clamp(−log2 w, 0, octaves) (w = 0: every octave).
float octave_limit(vec3 dpdx, vec3 dpdy, float octaves) {
    // BEGIN SOLUTION
    // TODO: w from the two derivatives, then the clamped −log2 w.
    // STUB: return TEXGL_TODO(octaves);
    float w = max(length(dpdx), length(dpdy));
    return clamp(-log2(w), 0.0, octaves);
    // END SOLUTION
}

// Marble: stripes across x, bent by turbulence: ½ + ½ sin(frequency·x + amplitude·turbulence(p, octaves, kept)), in
// [0, 1].
float marble(vec3 p, float frequency, float amplitude, float octaves, float kept) {
    // BEGIN SOLUTION
    // TODO: the sine of the phase, remapped from [−1, 1] to [0, 1].
    // STUB: return TEXGL_TODO(0.0);
    return 0.5 + 0.5 * sin(frequency * p.x + amplitude * turbulence(p, octaves, kept));
    // END SOLUTION
}

// Wood: rings around the z axis, made wavy by turbulence: frac(rings·r + amplitude·turbulence(p, octaves, kept)),
// with r = √(x² + y²) the distance to the axis; in [0, 1).
float wood(vec3 p, float rings, float amplitude, float octaves, float kept) {
    // BEGIN SOLUTION
    // TODO: r, then the fractional part of the ring's phase.
    // STUB: return TEXGL_TODO(0.0);
    return fract(rings * length(p.xy) + amplitude * turbulence(p, octaves, kept));
    // END SOLUTION
}

// A 3D table texture read trilinearly, as GL_LINEAR reads a 3D texture, with texelFetch: p in [0, 1]³ spans the
// n = textureSize(tex, 0) texels (n.x along x, n.y along y, n.z along z); in texels u = p·n − ½, texel i0 = ⌊u⌋
// and weight α = frac(u) along each axis; the 8 texels around u, each index wrapped (WRAP_REPEAT: i mod n;
// WRAP_CLAMP: clamped to [0, n − 1]), blended by the products of (1 − α) and α. Wrap p first (REPEAT: fract(p);
// CLAMP: clamp(p, −1, 2)), as GL does, so that far coordinates keep their fraction.
vec4 sample_volume(sampler3D tex, vec3 p, int wrap) {
    // BEGIN SOLUTION
    // TODO: n, u, i0 and α; then the 8 texels (texelFetch(tex, ivec3(i, j, k), 0)), wrapped, and their weights.
    // STUB: return TEXGL_TODO(vec4(0.0));
    ivec3 n = textureSize(tex, 0);
    p = wrap == WRAP_REPEAT ? fract(p) : clamp(p, -1.0, 2.0);
    vec3 u = p * vec3(n) - 0.5;
    vec3 corner = floor(u);
    vec3 a = u - corner;
    ivec3 i0 = ivec3(corner);
    vec4 sum = vec4(0.0);
    for (int c = 0; c < 8; ++c) {
        ivec3 o = ivec3(c & 1, (c >> 1) & 1, c >> 2);
        ivec3 i = i0 + o;  // in [−1, n] after the wrap of p above
        ivec3 j = wrap == WRAP_CLAMP ? clamp(i, ivec3(0), n - 1) : (i + n) % n;
        vec3 w = mix(1.0 - a, a, vec3(o));
        sum += w.x * w.y * w.z * texelFetch(tex, j, 0);
    }
    return sum;
    // END SOLUTION
}

// The material's colour at the object-space point p, whose screen derivatives are dpdx, dpdy (zero: unfiltered).
// Scale p (and its derivatives) by u_solid_scale; SOLID_VOLUME reads the volume at ½ + ½ q (its [0, 1]³ spans
// [−1, 1]³) with u_solid_wrap; the procedures blend u_solid_colour_a and _b by their value, with u_solid_octaves
// octaves of which octave_limit keeps `kept` (u_solid_frequency is marble's frequency and wood's rings).
vec3 solid_texture(vec3 p, vec3 dpdx, vec3 dpdy) {
    // BEGIN SOLUTION
    // TODO: the scaled point, the volume or the procedure with its clamped octaves, then the colour.
    // STUB: return TEXGL_TODO(vec3(0.0));
    vec3 q = p * u_solid_scale;
    if (u_solid_procedure == SOLID_VOLUME) return sample_volume(u_solid_volume, 0.5 + 0.5 * q, u_solid_wrap).rgb;
    float o = u_solid_octaves;
    float kept = octave_limit(dpdx * u_solid_scale, dpdy * u_solid_scale, o);
    float v = u_solid_procedure == SOLID_MARBLE ? marble(q, u_solid_frequency, u_solid_amplitude, o, kept)
            : u_solid_procedure == SOLID_WOOD ? wood(q, u_solid_frequency, u_solid_amplitude, o, kept)
            : turbulence(q, o, kept);
    return mix(u_solid_colour_a, u_solid_colour_b, v);
    // END SOLUTION
}
