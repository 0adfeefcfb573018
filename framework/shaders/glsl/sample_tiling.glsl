// Tiling by the 01_mapping hook: the slides' i = ⌊(u·s·n_x) mod n_x⌋, j likewise, read with texelFetch.
#include "hooks/mapping.glsl"
uniform sampler2D u_texture;
uniform vec2 u_repeat;

vec4 texgl_sample(vec2 uv) {
    return texelFetch(u_texture, tile_index(uv, u_repeat, textureSize(u_texture, 0)), 0);
}
