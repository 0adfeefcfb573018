// benchmarks/bench_filters.py: one filter over every pixel of a full-screen pass, alone (no mesh, no lighting, no
// derivatives), so its time is the filter's. The caller defines TEXGL_FILTER, an expression of st and lambda.
uniform sampler2D u_tex;
uniform vec2 u_scale;     // texture coordinates per pixel: below 1/size magnifies, above minifies
uniform float u_lambda;   // the level of detail, for the mip filters
layout(location = 0) out vec4 colour;

void main() {
    vec2 st = gl_FragCoord.xy * u_scale + vec2(0.0137, 0.0071);  // off the texel grid
    float lambda = u_lambda;
    colour = TEXGL_FILTER;
}
