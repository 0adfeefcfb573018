// Reconstruction and filtering by GL's own sampler (its filter, wrap and anisotropy are set on the texture).
uniform sampler2D u_texture;
vec4 texgl_sample(vec2 uv) { return texture(u_texture, uv); }
