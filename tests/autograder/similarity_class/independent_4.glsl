// An independent 01_mapping: one constant for the full turn.
const float TWO_PI = 2.0 * PI;

vec2 cylinder_uv(vec3 p) {
    float h = 0.5 * (p.z + 1.0);
    float rr = sqrt(p.x * p.x + p.y * p.y);
    if (rr <= 0.0) { return vec2(0.5, h); }
    float phi = acos(max(-1.0, min(1.0, p.x / rr)));
    return vec2(p.y < 0.0 ? 1.0 - phi / TWO_PI : phi / TWO_PI, h);
}

vec2 cylinder_uv_atan(vec3 p) {
    float h = 0.5 * (p.z + 1.0);
    float phi = atan(p.y, p.x);
    if (phi < 0.0) { phi += TWO_PI; }
    return vec2(phi / TWO_PI, h);
}

vec2 sphere_uv(vec3 p) {
    float rr = length(p);
    float phi = cylinder_uv(p).x;
    float th = rr > 0.0 ? acos(p.z / rr) : 0.0;
    return vec2(phi, th / PI);
}

vec2 planar_uv(vec3 p) { return vec2(0.5 + 0.5 * p.x, 0.5 + 0.5 * p.y); }

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    float fx = mod(uv.x * s.x * float(n.x), float(n.x));
    float fy = mod(uv.y * s.y * float(n.y), float(n.y));
    return ivec2(int(fx), int(fy));
}
