// 06's adaptive step: each pixel's next level, by the student's adaptive_level (antialiasing.glsl). A pixel's level
// is its sample 0's grid (the store's alpha − 1); only pixels at u_level are still subdividing.
uniform sampler2D u_samples;
uniform int u_level;
uniform int u_max_level;
uniform float u_threshold;
layout(location = 0) out vec4 frag_level;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 head = texelFetch(u_samples, ivec2(0), 0);
    int level = int(texelFetch(u_samples, pixel + ivec2(0, 1 + int(head.w)), 0).a + 0.5) - 1;
    int next = level == u_level ? adaptive_level(u_samples, pixel, level, u_threshold, u_max_level) : level;
    // a stub flags its pixels (−1: the renderer then stops subdividing and the resolve shows magenta)
    frag_level = vec4(texgl_not_implemented ? -1.0 : float(next), 0.0, 0.0, 1.0);
}
