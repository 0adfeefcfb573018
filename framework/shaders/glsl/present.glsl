// Shows a rendered image in a window (already sRGB-encoded, 8-bit, uploaded bottom row first), each texel a
// u_zoom × u_zoom square; u_origin is the image point (column, row from the top) at the window's top-left.
uniform sampler2D u_image;
uniform vec2 u_origin;
uniform float u_zoom;
out vec4 frag_colour;
void main() {
    ivec2 size = textureSize(u_image, 0);
    vec2 window = vec2(gl_FragCoord.x, float(size.y) - gl_FragCoord.y);  // from the top-left, as the image's rows
    ivec2 texel = ivec2(floor(u_origin + window / u_zoom));
    bool inside = all(greaterThanEqual(texel, ivec2(0))) && all(lessThan(texel, size));
    frag_colour = inside ? texelFetch(u_image, ivec2(texel.x, size.y - 1 - texel.y), 0) : vec4(0.0, 0.0, 0.0, 1.0);
}
