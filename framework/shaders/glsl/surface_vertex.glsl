// Surface vertex stage: object space in, world space and clip space out.
// The object-space position goes to the fragment stage too: the slides' intermediate mappings
// (cylinder, sphere, planar) are computed per fragment from it.
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;  // inverse transpose of the model's 3×3: normals stay normal under non-uniform scale

out vec3 v_world_pos;
out vec3 v_world_normal;
out vec3 v_object_pos;
out vec2 v_uv;

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    v_world_pos = world.xyz;
    v_world_normal = u_normal_matrix * in_normal;
    v_object_pos = in_position;
    v_uv = in_uv;
    gl_Position = u_view_proj * world;
}
