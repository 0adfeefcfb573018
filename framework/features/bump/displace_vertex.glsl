// The bump unit's vertex piece for a displacement (slide "Displacement map"): TEXGL_DISPLACE(p, n) = the student's
// displace(p, n, d) with the height d = u_bump_scale · h(uv · u_bump_repeat) (object units), read at level 0 (a
// vertex stage has no derivatives). The shading normal is the displaced surface's own, from the same hook: the
// vertex's neighbours one height texel away along its tangent frame, p ± ε P_u with the height at uv ± (ε, 0) and
// p ± ε P_v with the height at uv ± (0, ε), each moved by displace; the normal is the cross product of the two
// displaced differences, oriented as N = P_u × P_v orients the undisplaced one (the slides' N' = P'_u × P'_v, with
// P'_u, P'_v taken as central differences of the displaced surface, not from the first-order formula). Central
// differences over one texel either side are those of bump_normal.glsl's on-the-fly slopes, exact on the bilinear
// heights' linear pieces. The neighbours move along the vertex's own n (the mesh gives no ∂N/∂u): on a curved
// surface the ε·d·∂N/∂u term is left out, as bump_normal leaves it out; on a plane the normal is the exact one.
#include "hook_support.glsl"
#include "hooks/displace.glsl"
uniform sampler2D u_height;
uniform float u_bump_scale;
uniform vec2 u_bump_repeat;
flat out int v_displace_todo;
out vec3 v_displaced_normal;  // unit, object space: displaced_normal.glsl brings it to world space

float texgl_height(vec2 uv) {
    return u_bump_scale * textureLod(u_height, uv * u_bump_repeat, 0.0).r;
}

// displace at the point `along` (a tangent times ε) away from p, with the height there.
vec3 texgl_displaced_at(vec3 p, vec3 n, vec2 uv, vec3 along, vec2 step) {
    return displace(p + along, n, texgl_height(uv + step));
}

// The displaced surface's normal from its differences du, dv along u and v; n where they degenerate (parallel,
// or zero: a height that pinches the surface; or not finite), as tangents.py's frames fall back (same 1e-4 bound).
vec3 texgl_displaced_frame_normal(vec3 n, vec3 P_u, vec3 P_v, vec3 du, vec3 dv) {
    vec3 c = cross(du, dv) * (dot(cross(P_u, P_v), n) < 0.0 ? -1.0 : 1.0);  // a left-handed frame: flip
    float scale = length(du) * length(dv);
    bool finite = !(any(isnan(c)) || any(isinf(c)) || isinf(scale));
    return finite && length(c) > 1e-4 * scale ? normalize(c) : n;
}

vec3 texgl_displaced(vec3 p, vec3 n, vec2 uv, vec3 P_u, vec3 P_v) {
    vec2 e = 1.0 / (vec2(textureSize(u_height, 0)) * u_bump_repeat);  // one height texel, in uv
    vec3 moved = displace(p, n, texgl_height(uv));
    vec3 du = texgl_displaced_at(p, n, uv, e.x * P_u, vec2(e.x, 0.0)) - texgl_displaced_at(p, n, uv, -e.x * P_u, vec2(-e.x, 0.0));
    vec3 dv = texgl_displaced_at(p, n, uv, e.y * P_v, vec2(0.0, e.y)) - texgl_displaced_at(p, n, uv, -e.y * P_v, vec2(0.0, -e.y));
    v_displaced_normal = texgl_displaced_frame_normal(n, P_u, P_v, du, dv);
    v_displace_todo = texgl_not_implemented ? 1 : 0;
    return moved;
}
#define TEXGL_DISPLACE(p, n) texgl_displaced(p, n, in_uv, in_tangent_u, in_tangent_v)
