// Alternative correct 01_mapping hooks (tests only), at the edges of what the contracts allow: the y ≥ 0 test
// as y > 0 (so y = ±0 takes the other branch: u = 1 at the seam, which is accepted), a u of 0.999 on the axis
// (any u is right there), atan's negative half moved with ≤ (u = 1 at the seam), v by a reciprocal
// multiplication, planar by fma, tile_index by another product order, an integer floor-modulo and a clamp
// (rounding can never make the index invalid).

vec2 cylinder_uv(vec3 p) {
    float r = sqrt(p.x * p.x + p.y * p.y);
    if (r == 0.0) return vec2(0.999, (p.z + 1.0) * 0.5);
    float a = acos(clamp(p.x / r, -1.0, 1.0)) * (0.5 / PI);
    return vec2(p.y > 0.0 ? a : 1.0 - a, 0.5 * p.z + 0.5);
}

vec2 cylinder_uv_atan(vec3 p) {
    float u = (p.x == 0.0 && p.y == 0.0) ? 1.0 : atan(p.y, p.x) * (0.5 / PI);
    return vec2(u <= 0.0 ? u + 1.0 : u, fma(p.z, 0.5, 0.5));
}

vec2 sphere_uv(vec3 p) {
    float theta = atan(sqrt(p.x * p.x + p.y * p.y), p.z);
    return vec2(cylinder_uv(p).x, theta * (1.0 / PI));
}

vec2 planar_uv(vec3 p) {
    return fma(p.xy, vec2(0.5), vec2(0.5));
}

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    vec2 size = vec2(n);
    ivec2 i = ivec2(floor(uv * (s * size)));
    ivec2 q = ivec2(floor(vec2(i) / size));  // the floor quotient: i − n·q is the positive modulo
    return clamp(i - n * q, ivec2(0), n - 1);
}
