// Reconstruction and filtering by GL's own sampler (its filter, wrap and anisotropy are set on the sampler).
uniform sampler2D u_texture;
uniform vec2 u_repeat;  // tiling: the texture repeats s times across the mapping's [0,1] (slides: "Tiling")
#ifdef TEXGL_LOD_BIAS
uniform float u_lod_bias;  // GLSL's texture(sampler, P, bias): λ' = λ_base + bias (GL 4.6 §8.14.1)
vec4 texgl_sample(vec2 uv) { return texture(u_texture, uv * u_repeat, u_lod_bias); }
#else
vec4 texgl_sample(vec2 uv) { return texture(u_texture, uv * u_repeat); }
#endif
