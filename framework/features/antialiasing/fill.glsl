// 06's mask: before a block is shaded for some pixels only (adaptive's next level, or one class of a tile), those
// pixels get the background and their grid (alpha = 1 + u_level) at the far depth; the others keep depth 0, so the
// scene's fragments there fail the depth test before they are shaded (llvmpipe tests depth early for shaders that
// write none).
uniform sampler2D u_levels;  // which pixels: decide.glsl's levels, or a tile's pixel classes
uniform ivec2 u_origin;  // the block's lower-left corner in the store
uniform int u_level;
uniform vec3 u_background;
layout(location = 0) out vec4 frag_colour;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy) - u_origin;
    if (int(texelFetch(u_levels, pixel, 0).r + 0.5) != u_level) discard;
    frag_colour = vec4(u_background, float(1 + u_level));
    gl_FragDepth = 1.0;
}
