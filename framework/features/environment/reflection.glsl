// 05_environment's contribution to surface_main.glsl: the shaded colour blended with the environment seen in the
// mirror direction (slides "Texture d'environnement"), through the student's hooks (hooks/environment.glsl).
// u_environment is the six faces' strip (environment_support.glsl's layout) or, with TEXGL_ENV_SPHERE, the sphere
// map, which is made for the camera: its R is in eye space (GL's sphere map), u_env_view the world → eye rotation.
#include "hooks/environment.glsl"
uniform sampler2D u_environment;
uniform float u_reflectivity;
uniform mat3 u_env_view;

vec3 texgl_reflected(vec3 colour, vec3 N) {
    vec3 I = normalize(v_world_pos - u_camera_pos);  // from the eye to the surface
    if (dot(N, I) > 0.0) N = -N;  // two-sided, as lighting.glsl: the side that faces the eye
    vec3 R = reflect_dir(I, N);
#ifdef TEXGL_ENV_SPHERE
    vec3 env = sample_sphere_map(u_environment, u_env_view * R).rgb;
#else
    vec3 env = sample_cube(u_environment, R).rgb;
#endif
    float F = u_reflectivity;
#ifdef TEXGL_ENV_FRESNEL
    // Schlick's approximation of Fresnel's reflectance, with F(0°) = the reflectivity: a mirror that is dim
    // head-on still reflects almost everything at grazing incidence.
    F += (1.0 - F) * pow(1.0 - clamp(-dot(N, I), 0.0, 1.0), 5.0);
#endif
    return mix(colour, env, F);
}
#define TEXGL_RADIANCE(colour, N) texgl_reflected(colour, N)
