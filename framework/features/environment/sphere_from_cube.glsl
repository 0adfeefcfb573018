// The sphere map derived from the captured cube (slides: "on en dérive une sphere map"): each texel (s, t) of
// the map is the mirror ball's point N = (x, y, √(1 − x² − y²)), x = 2s − 1, y = 2t − 1, seen along −z in eye
// space; it reflects the view direction (0, 0, −1) into R = 2 N_z N − (0, 0, 1), looked up in the cube by GL's own
// samplerCube. Outside the ball's disc, the rim's direction R = (0, 0, −1), so that filtering at the rim reads it.
uniform samplerCube u_cube;
uniform ivec2 u_size;
uniform mat3 u_eye_to_world;
out vec4 frag_colour;

void main() {
    vec2 p = gl_FragCoord.xy / vec2(u_size) * 2.0 - 1.0;
    float r2 = dot(p, p);
    vec3 N = r2 < 1.0 ? vec3(p, sqrt(1.0 - r2)) : vec3(0.0, 0.0, 0.0);
    vec3 R = 2.0 * N.z * N - vec3(0.0, 0.0, 1.0);
    frag_colour = vec4(texture(u_cube, u_eye_to_world * R).rgb, 1.0);
}
