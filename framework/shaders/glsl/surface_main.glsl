// Surface fragment stage: base colour × texture, shaded, in linear RGB; magenta where a hook is a stub.
uniform vec3 u_base_colour;
out vec4 frag_colour;

void main() {
    vec3 albedo = u_base_colour;
#ifdef TEXGL_TEXTURE
    albedo *= texgl_sample(texgl_surface_uv()).rgb;
#endif
    vec3 colour = texgl_shade(albedo, normalize(v_world_normal), v_world_pos);
    frag_colour = vec4(texgl_not_implemented ? TEXGL_SENTINEL : colour, 1.0);
}
