// What the fragment stage receives from surface_vertex.glsl.
#include "hook_support.glsl"
in vec3 v_world_pos;
in vec3 v_world_normal;
in vec3 v_object_pos;
in vec2 v_uv;
#ifdef TEXGL_TANGENTS
in vec3 v_tangent_u;  // P_u and P_v in world space (not unit length, not orthogonal)
in vec3 v_tangent_v;
#endif
