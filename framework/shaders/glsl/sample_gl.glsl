// Reconstruction and filtering by GL's own sampler (its filter, wrap and anisotropy are set on the sampler).
uniform sampler2D u_texture;
uniform vec2 u_repeat;  // tiling: the texture repeats s times across the mapping's [0,1] (slides: "Tiling")
vec4 texgl_sample(vec2 uv) { return texture(u_texture, uv * u_repeat); }
