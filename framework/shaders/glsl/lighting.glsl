// Lambert and Phong shading in linear RGB, for up to TEXGL_MAX_LIGHTS directional or point lights.
#define TEXGL_MAX_LIGHTS 8
uniform int u_light_count;
uniform int u_light_kind[TEXGL_MAX_LIGHTS];     // 0 directional, 1 point
uniform vec3 u_light_vec[TEXGL_MAX_LIGHTS];     // directional: direction of travel; point: world position
uniform vec3 u_light_colour[TEXGL_MAX_LIGHTS];  // colour × intensity
uniform vec3 u_camera_pos;
uniform float u_ambient;
uniform float u_specular;
uniform float u_shininess;
// How much of light i reaches p (a shadow map's test: framework/features/shadow/ defines the function); 1 without.
#ifdef TEXGL_SHADOW
float texgl_visibility(int light, vec3 p);
#define TEXGL_VISIBILITY(i, p) texgl_visibility(i, p)
#else
#define TEXGL_VISIBILITY(i, p) 1.0
#endif

vec3 texgl_shade(vec3 albedo, vec3 n, vec3 p) {
#ifdef TEXGL_SHADING_UNLIT
    return albedo;
#else
    vec3 v = normalize(u_camera_pos - p);
    if (dot(n, v) < 0.0) n = -n;  // two-sided: the inside of an open cylinder is lit too
    vec3 colour = u_ambient * albedo;
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l = u_light_kind[i] == 0 ? -normalize(u_light_vec[i]) : normalize(u_light_vec[i] - p);
        float ndotl = max(dot(n, l), 0.0);
        vec3 light = u_light_colour[i] * TEXGL_VISIBILITY(i, p);
        colour += light * albedo * ndotl;
#ifdef TEXGL_SHADING_PHONG
        vec3 r = reflect(-l, n);
        if (ndotl > 0.0) colour += light * u_specular * pow(max(dot(r, v), 0.0), u_shininess);
#endif
    }
    return colour;
#endif
}
