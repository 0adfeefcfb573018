// What the fragment stage receives from surface_vertex.glsl, and the sentinel for unimplemented hooks.
in vec3 v_world_pos;
in vec3 v_world_normal;
in vec3 v_object_pos;
in vec2 v_uv;

// A hook stub returns TEXGL_TODO(value): it flags the fragment, which then renders magenta,
// so an unimplemented hook is visible and harmless (GLSL's sequence operator evaluates both, yields value).
bool texgl_not_implemented = false;
#define TEXGL_TODO(value) (texgl_not_implemented = true, value)
const vec3 TEXGL_SENTINEL = vec3(1.0, 0.0, 1.0);
