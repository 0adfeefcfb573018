// The bump unit's vertex piece for a displacement: TEXGL_DISPLACE(p, n) = the student's displace(p, n, d) with the
// height d = u_bump_scale · h(uv · u_bump_repeat) (object units), read at level 0 (a vertex stage has no
// derivatives). The fragment stage's normal is then bump_normal's on the same heights: the displaced surface's
// normal to first order, so the shading matches the bump map's and only silhouettes and shadows differ.
#include "hook_support.glsl"
#include "hooks/displace.glsl"
uniform sampler2D u_height;
uniform float u_bump_scale;
uniform vec2 u_bump_repeat;
flat out int v_displace_todo;

vec3 texgl_displaced(vec3 p, vec3 n, vec2 uv) {
    float d = u_bump_scale * textureLod(u_height, uv * u_bump_repeat, 0.0).r;
    vec3 moved = displace(p, n, d);
    v_displace_todo = texgl_not_implemented ? 1 : 0;
    return moved;
}
#define TEXGL_DISPLACE(p, n) texgl_displaced(p, n, in_uv)
