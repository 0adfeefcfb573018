// 05_environment: reflection from an environment captured around the reflective object (slides "Texture
// d'environnement"): the reflected direction, then where it lands in a cube map (six faces) or a sphere map.
//
// Directions are world-space vectors (z up). I is the incident direction, from the eye to the surface point;
// N is the surface's unit normal. Framework-provided (environment_support.glsl): texgl_cube_face(faces, face, st)
// and FACE_POSITIVE_X … FACE_NEGATIVE_Z; from hook_support.glsl: TEXGL_TODO.
#include "environment_support.glsl"

// The mirror direction of I about N (N unit length; I of any length up to 1e38, R has its length; past it
// 2 (N·I) overflows float32):
//   R = I − 2 (N·I) N
// Write the formula yourself (GLSL's reflect() computes the same; the autograder checks R against its float64 oracle).
vec3 reflect_dir(vec3 I, vec3 N) {
    // BEGIN SOLUTION
    // TODO: one dot product, one multiply-subtract.
    // STUB: return TEXGL_TODO(vec3(0.0));
    return I - 2.0 * dot(N, I) * N;
    // END SOLUTION
}

// Which cube face R points at, and where on it (GL 4.6 §8.13, table 8.19). The major axis is the component of
// largest magnitude, m_a; its sign picks the face:
//   face  major   s_c    t_c        face  major   s_c    t_c
//   +X 0  +r_x   −r_z   −r_y        −X 1  −r_x   +r_z   −r_y
//   +Y 2  +r_y   +r_x   +r_z        −Y 3  −r_y   +r_x   −r_z
//   +Z 4  +r_z   +r_x   −r_y        −Z 5  −r_z   −r_x   −r_y
//   s = (s_c/|m_a| + 1)/2,  t = (t_c/|m_a| + 1)/2
// Returns (face, s, t), the face index as a float (0 … 5). R is nonzero and finite (any length), each component
// 0 or a normal float (|r| ≥ 2⁻¹²⁶: GL flushes denormals to 0, so R = (1e-40, 0, 0) is the zero vector). Where two
// components tie for the largest magnitude (an edge or a corner of the cube) either face is right: GL leaves the
// choice to the implementation, and both faces' texels meet there.
vec3 cube_face_uv(vec3 R) {
    // BEGIN SOLUTION
    // TODO: the major axis (compare |r_x|, |r_y|, |r_z|), its sign, then s_c, t_c from the table, then s and t.
    // STUB: return TEXGL_TODO(vec3(0.0));
    vec3 a = abs(R);
    float face, sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        ma = a.x;
        face = R.x >= 0.0 ? 0.0 : 1.0;
        sc = R.x >= 0.0 ? -R.z : R.z;
        tc = -R.y;
    } else if (a.y >= a.z) {
        ma = a.y;
        face = R.y >= 0.0 ? 2.0 : 3.0;
        sc = R.x;
        tc = R.y >= 0.0 ? R.z : -R.z;
    } else {
        ma = a.z;
        face = R.z >= 0.0 ? 4.0 : 5.0;
        sc = R.z >= 0.0 ? R.x : -R.x;
        tc = -R.y;
    }
    return vec3(face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0));
    // END SOLUTION
}

// GL's sphere map (compatibility profile §12.1.3), for a unit R:
//   m = 2 √(r_x² + r_y² + (r_z + 1)²),   s = r_x/m + ½,   t = r_y/m + ½
// The map is a picture of a mirror ball seen along −z: the centre (½, ½) is R = (0, 0, 1), and the whole rim,
// |(s, t) − (½, ½)| = ½, is the one direction R = (0, 0, −1), where m = 0. There (m = 0 in float32) return a
// point on the rim: (1, ½) is the limit from +x. Never divide by zero: the result must be finite. Near
// R = (0, 0, −1) the squares flush to 0 (|r_x| < 1.1e-19): divide (r_x, r_y, r_z + 1) by its largest component
// before squaring, or (s, t) leaves the disc.
vec2 sphere_map_uv(vec3 R) {
    // BEGIN SOLUTION
    // TODO: m, the guard for m = 0, then s and t.
    // STUB: return TEXGL_TODO(vec2(0.0));
    vec3 q = vec3(R.xy, R.z + 1.0);
    vec3 a = abs(q);
    float big = max(max(a.x, a.y), a.z);
    if (big == 0.0) return vec2(1.0, 0.5);
    float m = 2.0 * big * length(q / big);  // scaled first: r_x² flushes to 0 for |r_x| < 1.1e-19
    return R.xy / m + 0.5;
    // END SOLUTION
}

// The environment's colour in direction R from the six faces: cube_face_uv, then that face at (s, t) with
// texgl_cube_face(faces, face, st).
vec4 sample_cube(sampler2D faces, vec3 R) {
    // BEGIN SOLUTION
    // TODO: two lines.
    // STUB: return TEXGL_TODO(vec4(0.0));
    vec3 f = cube_face_uv(R);
    return texgl_cube_face(faces, int(f.x), f.yz);
    // END SOLUTION
}

// The environment's colour in direction R from the sphere map: sphere_map_uv, then GL's texture().
vec4 sample_sphere_map(sampler2D sphere, vec3 R) {
    // BEGIN SOLUTION
    // TODO: one line.
    // STUB: return TEXGL_TODO(vec4(0.0));
    return texture(sphere, sphere_map_uv(R));
    // END SOLUTION
}
