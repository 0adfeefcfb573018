// 06's resolve: each output pixel from the sample store, by the student's resolve_pixel (antialiasing.glsl).
uniform sampler2D u_samples;  // the sample store (store.py's layout)
uniform float u_radius;
uniform int u_filter;  // FILTER_BOX … FILTER_LANCZOS
layout(location = 0) out vec4 frag_colour;

void main() {
    vec4 colour = resolve_pixel(u_samples, ivec2(gl_FragCoord.xy), u_radius, u_filter);
    frag_colour = texgl_not_implemented ? vec4(TEXGL_SENTINEL, 1.0) : colour;
}
