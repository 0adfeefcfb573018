// GL's own cube-map sampling, as a peer of cube_face_uv: u_peer_cube holds in each texel (face, i, j, 1), read
// NEAREST at direction R (no TEXTURE_CUBE_MAP_SEAMLESS: one face per lookup).
uniform sampler2D u_directions;
uniform samplerCube u_peer_cube;
out vec4 peer_texel;

void main() {
    peer_texel = texture(u_peer_cube, texelFetch(u_directions, ivec2(gl_FragCoord.xy), 0).xyz);
}
