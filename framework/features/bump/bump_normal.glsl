// The bump unit's fragment piece: TEXGL_NORMAL(N) = the student's bump_normal(N, P_u, P_v, d_u, d_v), with the
// height's derivatives along the mesh's u and v from height_gradients' texture (TEXGL_BUMP_PRECOMPUTED) or from
// central differences of the heights one texel either side (TEXGL_BUMP_ON_THE_FLY). The height is
// d = u_bump_scale · h(st), st = uv · u_bump_repeat, so ∂d/∂u = repeat_s · ∂d/∂s; times u_bump_world (object units
// to world units) since N, P_u and P_v are in world space.
#include "hooks/bump.glsl"
uniform sampler2D u_height;  // the heights in .r, GL_LINEAR, the bump's wrap mode
uniform float u_bump_scale;
uniform vec2 u_bump_repeat;
uniform float u_bump_world;
uniform int u_bump_todo;  // height_gradients is a stub
#ifdef TEXGL_BUMP_PRECOMPUTED
uniform sampler2D u_height_gradients;  // (∂d/∂s, ∂d/∂t) per texel, scale applied: the student's height_gradients
#endif

// (∂d/∂s, ∂d/∂t) at st.
vec2 texgl_height_slope(vec2 st) {
#ifdef TEXGL_BUMP_PRECOMPUTED
    return texture(u_height_gradients, st).xy;
#else
    // Bilinear heights differenced one texel either side: the same as bilinearly interpolating height_gradients'
    // texel differences wherever the two neighbours lie inside the image (or wrap by REPEAT).
    vec2 texel = 1.0 / vec2(textureSize(u_height, 0));
    float ds = texture(u_height, st + vec2(texel.x, 0.0)).r - texture(u_height, st - vec2(texel.x, 0.0)).r;
    float dt = texture(u_height, st + vec2(0.0, texel.y)).r - texture(u_height, st - vec2(0.0, texel.y)).r;
    return vec2(ds, dt) / (2.0 * texel) * u_bump_scale;
#endif
}

vec3 texgl_bumped(vec3 N) {
    vec2 slope = texgl_height_slope(v_uv * u_bump_repeat) * u_bump_repeat * u_bump_world;
    if (u_bump_todo != 0) texgl_not_implemented = true;
    return bump_normal(N, v_tangent_u, v_tangent_v, slope.x, slope.y);
}
#define TEXGL_NORMAL(N) texgl_bumped(N)
