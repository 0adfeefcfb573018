// The surface texture's contribution to surface_main.glsl: albedo × the texel its mapping and filter give.
#define TEXGL_ALBEDO(albedo) ((albedo) * texgl_sample(texgl_surface_uv()).rgb)
