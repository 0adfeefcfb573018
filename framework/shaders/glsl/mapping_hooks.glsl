// Texture coordinates from the slides' intermediate functions ("fonction intermédiaire"), per fragment,
// from the object-space position: the 01_mapping hooks.
#include "hooks/mapping.glsl"

vec2 texgl_surface_uv() {
#if defined(TEXGL_MAPPING_CYLINDER)
    return cylinder_uv(v_object_pos);
#elif defined(TEXGL_MAPPING_CYLINDER_ATAN)
    return cylinder_uv_atan(v_object_pos);
#elif defined(TEXGL_MAPPING_SPHERE)
    return sphere_uv(v_object_pos);
#else
    return planar_uv(v_object_pos);
#endif
}
