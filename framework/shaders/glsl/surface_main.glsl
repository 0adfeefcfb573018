// Surface fragment stage: albedo, normal, shading, radiance, in linear RGB; magenta where a hook is a stub.
// Three points where a feature unit's piece (composed before this one) changes the surface, each a macro
// that the piece #defines (one unit per point; unset, the value passes through):
//   TEXGL_ALBEDO(albedo)      the base colour × a texture (framework/shaders/glsl/texture_albedo.glsl)
//   TEXGL_NORMAL(N)           the world-space unit normal, perturbed (a bump map)
//   TEXGL_RADIANCE(colour, N) the shaded colour, blended with what else reaches the eye (a reflection)
#ifndef TEXGL_ALBEDO
#define TEXGL_ALBEDO(albedo) (albedo)
#endif
#ifndef TEXGL_NORMAL
#define TEXGL_NORMAL(N) (N)
#endif
#ifndef TEXGL_RADIANCE
#define TEXGL_RADIANCE(colour, N) (colour)
#endif
uniform vec3 u_base_colour;
out vec4 frag_colour;

void main() {
    vec3 albedo = TEXGL_ALBEDO(u_base_colour);
    vec3 N = TEXGL_NORMAL(normalize(v_world_normal));
    vec3 colour = TEXGL_RADIANCE(texgl_shade(albedo, N, v_world_pos), N);
    frag_colour = vec4(texgl_not_implemented ? TEXGL_SENTINEL : colour, 1.0);
}
