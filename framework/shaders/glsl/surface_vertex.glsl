// Surface vertex stage: object space in, world space and clip space out.
// The object-space position goes to the fragment stage too: the slides' intermediate mappings
// (cylinder, sphere, planar) are computed per fragment from it.
// A feature unit's vertex piece (composed before this one) may #define TEXGL_DISPLACE(p, n): the object-space
// position moved along the normal (a displacement map). With TEXGL_TANGENTS the mesh carries its tangent frame
// (P_u, P_v: the position's derivatives along u and v), which the fragment stage gets in world space.
#ifndef TEXGL_DISPLACE
#define TEXGL_DISPLACE(p, n) (p)
#endif
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
#ifdef TEXGL_TANGENTS
layout(location = 3) in vec3 in_tangent_u;
layout(location = 4) in vec3 in_tangent_v;
out vec3 v_tangent_u;
out vec3 v_tangent_v;
#endif

uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;  // inverse transpose of the model's 3×3: normals stay normal under non-uniform scale

out vec3 v_world_pos;
out vec3 v_world_normal;
out vec3 v_object_pos;
out vec2 v_uv;

void main() {
    vec3 p = TEXGL_DISPLACE(in_position, in_normal);
    vec4 world = u_model * vec4(p, 1.0);
    v_world_pos = world.xyz;
    v_world_normal = u_normal_matrix * in_normal;
    v_object_pos = p;
    v_uv = in_uv;
#ifdef TEXGL_TANGENTS
    // Tangents are derivatives of the position: they transform by the model's 3×3 itself, not its inverse transpose.
    v_tangent_u = mat3(u_model) * in_tangent_u;
    v_tangent_v = mat3(u_model) * in_tangent_v;
#endif
    gl_Position = u_view_proj * world;
}
