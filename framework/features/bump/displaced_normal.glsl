// The bump unit's fragment piece for a displacement: TEXGL_NORMAL(N) = the displaced surface's normal that the
// vertex stage computed from the student's displace (displace_vertex.glsl), interpolated and brought to world space
// by the normal matrix (the inverse transpose, as for every normal). The interpolated undisplaced N is not used:
// the shading shows the displaced mesh, at its own density, and bump_normal plays no part.
#include "hook_support.glsl"
uniform mat3 u_normal_matrix;
in vec3 v_displaced_normal;
flat in int v_displace_todo;  // displace is a stub

vec3 texgl_displaced_normal() {
    if (v_displace_todo != 0) texgl_not_implemented = true;
    return normalize(u_normal_matrix * v_displaced_normal);
}
#define TEXGL_NORMAL(N) texgl_displaced_normal()
