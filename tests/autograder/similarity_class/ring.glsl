// The ring's file: one student's own buggy 01_mapping (atan's arguments swapped), written apart from the
// solution; tests/autograder/test_batch_similarity.py makes six near-copies of it with renamed variables.
vec2 cylinder_uv(vec3 p) {
    float radius = sqrt(p.x * p.x + p.y * p.y);
    if (radius == 0.0) {
        return vec2(0.0, (p.z + 1.0) / 2.0);
    }
    float angle = acos(p.x / radius) / (2.0 * PI);
    if (p.y < 0.0) {
        angle = 1.0 - angle;
    }
    return vec2(angle, (p.z + 1.0) / 2.0);
}

vec2 cylinder_uv_atan(vec3 p) {
    float angle = atan(p.x, p.y) / (2.0 * PI);
    if (angle < 0.0) {
        angle = angle + 1.0;
    }
    return vec2(angle, (p.z + 1.0) / 2.0);
}

vec2 sphere_uv(vec3 p) {
    float radius = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    float u = cylinder_uv(p).x;
    float v = acos(p.z / radius) / PI;
    return vec2(u, v);
}

vec2 planar_uv(vec3 p) {
    float u = p.x * 0.5 + 0.5;
    float v = p.y * 0.5 + 0.5;
    return vec2(u, v);
}

ivec2 tile_index(vec2 uv, vec2 s, ivec2 n) {
    int i = int(mod(uv.x * s.x * float(n.x), float(n.x)));
    int j = int(mod(uv.y * s.y * float(n.y), float(n.y)));
    return ivec2(i, j);
}
