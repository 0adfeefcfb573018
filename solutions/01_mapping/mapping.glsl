// 01_mapping: the slides' intermediate functions ("Mappings par une fonction intermédiaire") and tiling.
// Each mapping takes a point p in the object's own space. The cylinder and the sphere are centred on the
// origin with their axis along z, as on the slides; the results are texture coordinates (u, v).
// PI, WRAP_* and TEXGL_TODO come from the framework (hook_support.glsl).

// Cylinder, arccos form (slide "Mapping d'un rectangle à un cylindre"), for -1 ≤ z ≤ 1:
//   u = arccos(x/r) / 2π        if y ≥ 0
//   u = 1 − arccos(x/r) / 2π    if y < 0          with r = √(x² + y²), so 0 ≤ u < 1
//   v = (z + 1) / 2
// Pitfalls: on the axis r = 0 (any u is right; return one, not NaN); rounding can push x/r just past ±1,
// where acos is undefined in GLSL: clamp it.
vec2 cylinder_uv(vec3 p) {
    // BEGIN SOLUTION
    // TODO: compute r, then u with its two branches (y ≥ 0 and y < 0), then v.
    // STUB: return TEXGL_TODO(vec2(0.0));
    // Divide by max(|x|, |y|) first: x² + y² underflows (flushed to 0 below ~1e-19) or overflows (above ~1e19).
    float m = max(abs(p.x), abs(p.y));
    vec2 q = m > 0.0 ? p.xy / m : vec2(0.0);
    float r = length(q);
    float c = r > 0.0 ? clamp(q.x / r, -1.0, 1.0) : 1.0;
    float a = acos(c) / (2.0 * PI);
    return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);
    // END SOLUTION
}

// Cylinder, arctangent form (the same slide, "ou encore"): u = tan⁻¹(y/x) / 2π, brought into [0, 1).
// tan⁻¹(y/x) alone only covers half the circle: use the two-argument atan(y, x) of GLSL, whose result
// is in [−π, π], and move the negative half up by one turn. v as above.
vec2 cylinder_uv_atan(vec3 p) {
    // BEGIN SOLUTION
    // TODO: u from atan(y, x), in [0, 1); v = (z + 1) / 2.
    // STUB: return TEXGL_TODO(vec2(0.0));
    float u = (p.x == 0.0 && p.y == 0.0) ? 0.0 : atan(p.y, p.x) / (2.0 * PI);
    return vec2(u < 0.0 ? u + 1.0 : u, (p.z + 1.0) * 0.5);
    // END SOLUTION
}

// Sphere (slide "Mapping d'un rectangle à une sphère"):
//   u = arccos(x / √(x² + y²)) / 2π    if y ≥ 0,    1 − arccos(x / √(x² + y²)) / 2π    if y < 0
//   v = arccos(z / r) / π              with r = √(x² + y² + z²): v = 0 at the north pole (z = r)
// Pitfalls: at the poles x = y = 0 and u is free (return one value, not NaN). Near the poles arccos(z/r)
// loses precision in float32 (acos(1 − ε) ≈ √(2ε)): θ = atan(√(x² + y²), z) is the stable form.
vec2 sphere_uv(vec3 p) {
    // BEGIN SOLUTION
    // TODO: u as for the cylinder, from x and y; v from the polar angle θ.
    // STUB: return TEXGL_TODO(vec2(0.0));
    float m = max(max(abs(p.x), abs(p.y)), abs(p.z));  // scaled, as in cylinder_uv: no under- or overflow
    vec3 q = m > 0.0 ? p / m : p;
    float theta = atan(length(q.xy), q.z);
    return vec2(cylinder_uv(p).x, theta / PI);
    // END SOLUTION
}

// Planar projection along z ("coordonnées de projection"): the square −1 ≤ x, y ≤ 1 onto [0, 1]².
vec2 planar_uv(vec3 p) {
    // BEGIN SOLUTION
    // TODO: u from x, v from y.
    // STUB: return TEXGL_TODO(vec2(0.0));
    return (p.xy + 1.0) * 0.5;
    // END SOLUTION
}

// Tiling (slide "Tiling"): the texel (i, j) of an n_x × n_y texture repeated s times, at (u, v):
//   i = ⌊(u·s·n_x) mod n_x⌋,    j = ⌊(v·s·n_y) mod n_y⌋
// The modulo must be positive for negative coordinates (−0.5 mod 4 = 3.5). GLSL's float mod(x, y) is
// x − y·⌊x/y⌋ and follows y's sign, as needed; the integer % is undefined for negative operands, and C's
// fmod follows x's sign: both are wrong here.
ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    // BEGIN SOLUTION
    // TODO: scale to texels, take the positive modulo, then the integer part.
    // STUB: return TEXGL_TODO(ivec2(0));
    vec2 size = vec2(n);
    // Past |u·s·n| = 2²⁴ the float mod rounds (to n, or below 0): the clamp keeps the index in range.
    return clamp(ivec2(mod(floor(uv * s * size), size)), ivec2(0), n - 1);
    // END SOLUTION
}
