// Reconstruction by the 02_reconstruction hooks, which read texels with texelFetch (the sampler's
// filter does not reach them); the wrap mode is the scene's.
#include "hooks/reconstruction.glsl"
uniform sampler2D u_texture;
uniform vec2 u_repeat;

vec4 texgl_sample(vec2 uv) {
    vec2 st = uv * u_repeat;
#if defined(TEXGL_FILTER_NEAREST)
    return sample_nearest(u_texture, st, TEXGL_WRAP);
#elif defined(TEXGL_FILTER_HERMITE)
    return sample_hermite(u_texture, st, TEXGL_WRAP);
#else
    return sample_bilinear(u_texture, st, TEXGL_WRAP);
#endif
}
