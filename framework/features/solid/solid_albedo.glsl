// 07_solid: the solid unit's albedo, the student's solid_texture at the fragment's object-space point (their
// object_point of the world position, so the pattern moves with the object), filtered as the scene says:
//   TEXGL_SOLID_CLAMP        solid_texture(p, ∂p/∂x, ∂p/∂y): the hooks drop the octaves the pixel cannot show
//   TEXGL_SOLID_NONE         solid_texture(p, 0, 0): every octave, aliased where they are finer than a pixel
//   TEXGL_SOLID_SUPERSAMPLE  the mean of TEXGL_SOLID_SAMPLES² unfiltered points on a regular grid over the pixel's
//                            footprint p + a·∂p/∂x + b·∂p/∂y, a, b in (−½, ½): a box filter, by brute force
#include "hooks/solid.glsl"
uniform mat4 u_model;

vec3 texgl_solid_albedo() {
    vec3 p = object_point(v_world_pos, u_model);
    vec3 dpdx = dFdx(p);
    vec3 dpdy = dFdy(p);
#if defined(TEXGL_SOLID_SUPERSAMPLE)
    vec3 sum = vec3(0.0);
    for (int i = 0; i < TEXGL_SOLID_SAMPLES; ++i) {
        for (int j = 0; j < TEXGL_SOLID_SAMPLES; ++j) {
            vec2 o = (vec2(i, j) + 0.5) / float(TEXGL_SOLID_SAMPLES) - 0.5;
            sum += solid_texture(p + o.x * dpdx + o.y * dpdy, vec3(0.0), vec3(0.0));
        }
    }
    return sum / float(TEXGL_SOLID_SAMPLES * TEXGL_SOLID_SAMPLES);
#elif defined(TEXGL_SOLID_NONE)
    return solid_texture(p, vec3(0.0), vec3(0.0));
#else
    return solid_texture(p, dpdx, dpdy);
#endif
}

#define TEXGL_ALBEDO(albedo) ((albedo) * texgl_solid_albedo())
