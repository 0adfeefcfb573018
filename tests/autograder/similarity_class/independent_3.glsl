// An independent 01_mapping: dot products and compound assignments.
vec2 cylinder_uv(vec3 p) {
    vec2 d = p.xy;
    float len2 = dot(d, d);
    float u = 0.0;
    if (len2 > 0.0) {
        u = acos(clamp(d.x * inversesqrt(len2), -1.0, 1.0)) / (2.0 * PI);
        u = (d.y >= 0.0) ? u : 1.0 - u;
    }
    return vec2(u, (1.0 + p.z) / 2.0);
}

vec2 cylinder_uv_atan(vec3 p) {
    float u = 0.0;
    if (p.x != 0.0 || p.y != 0.0) {
        u = fract(atan(p.y, p.x) / (2.0 * PI) + 1.0);
    }
    return vec2(u, (1.0 + p.z) / 2.0);
}

vec2 sphere_uv(vec3 p) {
    vec2 c = cylinder_uv(p);
    float theta = atan(length(p.xy), p.z);
    return vec2(c.x, theta / PI);
}

vec2 planar_uv(vec3 p) {
    vec2 uv = p.xy;
    uv += 1.0;
    uv /= 2.0;
    return uv;
}

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    vec2 size = vec2(n);
    vec2 x = uv * s * size;
    x = mod(x, size);
    ivec2 r = ivec2(x);
    return clamp(r, ivec2(0, 0), n - 1);
}
