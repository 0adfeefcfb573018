// Alternative correct 01_mapping hooks (tests only): u through the half-angle tangent, sphere v through
// asin, tile_index by flooring first and wrapping the integer.

vec2 cylinder_uv(vec3 p) {
    float r = length(p.xy);
    // half-angle: θ = 2·atan(y, r + x), well defined except on the negative x axis
    float theta = (r + p.x) > 0.0 ? 2.0 * atan(p.y, r + p.x) : PI;
    float u = theta / (2.0 * PI);
    return vec2(u < 0.0 ? u + 1.0 : u, (p.z + 1.0) * 0.5);
}

vec2 cylinder_uv_atan(vec3 p) {
    float u = atan(p.y, p.x) / (2.0 * PI);
    u = u - floor(u);
    return vec2(u == u ? u : 0.0, (p.z + 1.0) * 0.5);
}

vec2 sphere_uv(vec3 p) {
    float r = length(p);
    float v = r > 0.0 ? 0.5 - asin(clamp(p.z / r, -1.0, 1.0)) / PI : 0.0;  // θ = π/2 − latitude
    return vec2(cylinder_uv(p).x, v);
}

vec2 planar_uv(vec3 p) {
    return p.xy * 0.5 + vec2(0.5);
}

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    ivec2 i = ivec2(floor(uv * s * vec2(n)));
    // positive integer modulo with non-negative operands only (GLSL's % is undefined for negative ones)
    ivec2 r;
    for (int k = 0; k < 2; ++k) r[k] = i[k] >= 0 ? i[k] % n[k] : n[k] - 1 - (-i[k] - 1) % n[k];
    return r;
}
