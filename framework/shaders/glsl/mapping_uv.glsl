// Texture coordinates from the mesh's own parameterisation.
vec2 texgl_surface_uv() { return v_uv; }
