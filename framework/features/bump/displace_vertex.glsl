// The bump unit's vertex piece for a displacement (slide "Displacement map"): TEXGL_DISPLACE(p, n) = the student's
// displace(p, n, d) with the height d = u_bump_scale · h(uv · u_bump_repeat) (object units), read at level 0 (a
// vertex stage has no derivatives).
// The shading normal is the displaced surface's own, from the same hook (so the shading shows what the vertices
// do, at the mesh's density; bump_normal plays no part): the vertex's neighbours one height texel ε either side
// along its tangent frame, at p ± ε P_u with the normal n ± ε N_u and the height at uv ± (ε, 0), likewise along v,
// each moved by displace as that neighbour vertex would be; the normal is the cross product of the two displaced
// differences, oriented as N = P_u × P_v orients n (the slides' N' = P'_u × P'_v with P'_u, P'_v central
// differences of the displaced surface instead of the first-order formula: nothing is dropped, d ∂N/∂u included,
// so it is the displaced surface's normal on a curved surface too). N_u, N_v are the mesh's interpolated normal's
// derivatives (the "normal_derivatives" attribute, framework/geometry/tangents.py). Central differences one
// texel either side are bump_normal.glsl's on-the-fly slopes: exact on the bilinear heights' linear pieces.
#include "hook_support.glsl"
#include "hooks/displace.glsl"
uniform sampler2D u_height;
uniform float u_bump_scale;
uniform vec2 u_bump_repeat;
in vec3 in_normal_u;  // ∂n/∂u, ∂n/∂v (object space)
in vec3 in_normal_v;
flat out int v_displace_todo;
out vec3 v_displaced_normal;  // unit, object space: displaced_normal.glsl brings it to world space

float texgl_height(vec2 uv) {
    return u_bump_scale * textureLod(u_height, uv * u_bump_repeat, 0.0).r;
}

// The neighbour `e` along uv (e = ±ε along one axis), displaced: its point, normal and height.
vec3 texgl_displaced_neighbour(vec3 p, vec3 n, vec2 uv, vec3 P_u, vec3 P_v, vec3 N_u, vec3 N_v, vec2 e) {
    return displace(p + e.x * P_u + e.y * P_v, normalize(n + e.x * N_u + e.y * N_v), texgl_height(uv + e));
}

// The displaced surface's unit normal from its differences du, dv along u and v; n where they degenerate
// (parallel or zero: a height that pinches the surface; not finite), the bound tangents.py's frames fall back at.
vec3 texgl_displaced_frame_normal(vec3 n, vec3 P_u, vec3 P_v, vec3 du, vec3 dv) {
    vec3 c = cross(du, dv) * (dot(cross(P_u, P_v), n) < 0.0 ? -1.0 : 1.0);  // a left-handed frame: flip
    float scale = length(du) * length(dv);
    bool finite = !(any(isnan(c)) || any(isinf(c)) || isinf(scale));
    return finite && length(c) > 1e-4 * scale ? normalize(c) : n;
}

vec3 texgl_displaced(vec3 p, vec3 n, vec2 uv, vec3 P_u, vec3 P_v, vec3 N_u, vec3 N_v) {
    vec2 e = 1.0 / (vec2(textureSize(u_height, 0)) * u_bump_repeat);  // one height texel, in uv
    vec3 moved = displace(p, n, texgl_height(uv));
    vec3 du = texgl_displaced_neighbour(p, n, uv, P_u, P_v, N_u, N_v, vec2(e.x, 0.0))
              - texgl_displaced_neighbour(p, n, uv, P_u, P_v, N_u, N_v, vec2(-e.x, 0.0));
    vec3 dv = texgl_displaced_neighbour(p, n, uv, P_u, P_v, N_u, N_v, vec2(0.0, e.y))
              - texgl_displaced_neighbour(p, n, uv, P_u, P_v, N_u, N_v, vec2(0.0, -e.y));
    v_displaced_normal = texgl_displaced_frame_normal(n, P_u, P_v, du, dv);
    v_displace_todo = texgl_not_implemented ? 1 : 0;
    return moved;
}
#define TEXGL_DISPLACE(p, n) texgl_displaced(p, n, in_uv, in_tangent_u, in_tangent_v, in_normal_u, in_normal_v)
