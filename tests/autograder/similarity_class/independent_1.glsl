// An independent 01_mapping: atan throughout.
vec2 cylinder_uv(vec3 p) {
    float t = atan(p.y, p.x);
    float u = t >= 0.0 ? t / (2.0 * PI) : 1.0 + t / (2.0 * PI);
    if (p.x == 0.0 && p.y == 0.0) u = 0.0;
    return vec2(u, 0.5 * p.z + 0.5);
}

vec2 cylinder_uv_atan(vec3 p) { return cylinder_uv(p); }

vec2 sphere_uv(vec3 p) {
    float rho = length(p.xy);
    return vec2(cylinder_uv(p).x, atan(rho, p.z) / PI);
}

vec2 planar_uv(vec3 p) { return 0.5 * p.xy + vec2(0.5); }

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    vec2 t = uv * s * vec2(n);
    vec2 m = t - vec2(n) * floor(t / vec2(n));
    return ivec2(floor(m));
}
