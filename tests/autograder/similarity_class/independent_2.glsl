// An independent 01_mapping: helper functions.
float turn(float a) { return a < 0.0 ? a + 1.0 : a; }
float height(float z) { return (z + 1.0) * 0.5; }

vec2 cylinder_uv(vec3 p) {
    float l = length(p.xy);
    float c = l > 0.0 ? clamp(p.x / l, -1.0, 1.0) : 1.0;
    float a = acos(c) / (2.0 * PI);
    if (p.y < 0.0) a = 1.0 - a;
    return vec2(a, height(p.z));
}

vec2 cylinder_uv_atan(vec3 p) {
    if (p.x == 0.0 && p.y == 0.0) return vec2(0.0, height(p.z));
    return vec2(turn(atan(p.y, p.x) / (2.0 * PI)), height(p.z));
}

vec2 sphere_uv(vec3 p) {
    float l = length(p);
    float v = l > 0.0 ? acos(clamp(p.z / l, -1.0, 1.0)) / PI : 0.0;
    return vec2(cylinder_uv(p).x, v);
}

vec2 planar_uv(vec3 p) { return vec2(height(p.x), height(p.y)); }

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    ivec2 k = ivec2(floor(mod(uv * s * vec2(n), vec2(n))));
    return min(max(k, ivec2(0)), n - ivec2(1));
}
