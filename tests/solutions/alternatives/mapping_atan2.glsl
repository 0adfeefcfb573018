// Alternative correct 01_mapping hooks (tests only): other formulas than the solution's, which the oracles'
// tolerances must accept too. cylinder_uv by atan2 and fract; sphere v by the slides' acos(z/r); planar
// by mix; tile_index by the slides' literal order (modulo, then floor) with x − n·⌊x/n⌋ written out.

vec2 cylinder_uv(vec3 p) {
    float u = fract(atan(p.y, p.x) / (2.0 * PI) + 1.0);  // atan(0, 0) is undefined: any u on the axis
    if (p.x == 0.0 && p.y == 0.0) u = 0.5;
    return vec2(u, 0.5 * p.z + 0.5);
}

vec2 cylinder_uv_atan(vec3 p) {
    // single-argument tan⁻¹(y/x), with the quadrants put back by hand
    if (p.x == 0.0) return vec2(p.y > 0.0 ? 0.25 : (p.y < 0.0 ? 0.75 : 0.0), (p.z + 1.0) / 2.0);
    float a = atan(p.y / p.x);                 // in (−π/2, π/2)
    if (p.x < 0.0) a += PI;                    // left half
    else if (a < 0.0) a += 2.0 * PI;           // lower right quarter
    return vec2(a / (2.0 * PI), (p.z + 1.0) / 2.0);
}

vec2 sphere_uv(vec3 p) {
    float rxy = sqrt(p.x * p.x + p.y * p.y);
    float u = 0.0;
    if (rxy > 0.0) {
        float a = acos(clamp(p.x / rxy, -1.0, 1.0)) / (2.0 * PI);
        u = p.y < 0.0 ? 1.0 - a : a;
    }
    float r = length(p);
    float v = r > 0.0 ? acos(clamp(p.z / r, -1.0, 1.0)) / PI : 0.0;  // the slide's arccos(z/r)/π
    return vec2(u, v);
}

vec2 planar_uv(vec3 p) {
    return vec2(mix(0.0, 1.0, 0.5 * p.x + 0.5), mix(0.0, 1.0, 0.5 * p.y + 0.5));
}

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    vec2 size = vec2(n);
    vec2 x = uv * s * size;
    vec2 m = x - size * floor(x / size);         // the positive modulo, as GLSL's mod()
    return clamp(ivec2(floor(m)), ivec2(0), n - 1);  // rounding can land m on n itself: keep the index valid
}
