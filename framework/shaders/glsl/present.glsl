// Shows a rendered image in a window, texel for pixel (the image is already sRGB-encoded, 8-bit).
uniform sampler2D u_image;
out vec4 frag_colour;
void main() { frag_colour = texelFetch(u_image, ivec2(gl_FragCoord.xy), 0); }
