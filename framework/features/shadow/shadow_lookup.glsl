// The shadow unit's fragment piece: texgl_visibility(light, p), which lighting.glsl declares under TEXGL_SHADOW:
// 1 where p is lit by the shadowed light, 0 where something lies between (its depth in the light's map is smaller
// by more than the bias), a 3×3 average of those tests (percentage-closer filtering) to soften the map's texels.
// p is first moved off the surface along its geometric normal by u_shadow_offset (1.5 map texels, in world units):
// a surface tilted to the light crosses several depths within one texel, and would shadow itself in stripes.
uniform sampler2D u_shadow_map;
uniform mat4 u_shadow_matrix;  // world → the map's clip space
uniform int u_shadow_light;
uniform int u_shadow_ready;  // 0 while the shadow pass itself draws
uniform float u_shadow_bias;  // depth units
uniform float u_shadow_offset;  // world units

float texgl_visibility(int light, vec3 p) {
    if (u_shadow_ready == 0 || light != u_shadow_light) return 1.0;
    vec4 clip = u_shadow_matrix * vec4(p + normalize(v_world_normal) * u_shadow_offset, 1.0);
    vec3 c = clip.xyz / clip.w * 0.5 + 0.5;
    if (any(lessThan(c, vec3(0.0))) || any(greaterThan(c, vec3(1.0)))) return 1.0;  // outside the map: lit
    vec2 texel = 1.0 / vec2(textureSize(u_shadow_map, 0));
    float lit = 0.0;
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            lit += c.z - u_shadow_bias > texture(u_shadow_map, c.xy + vec2(i, j) * texel).r ? 0.0 : 1.0;
    return lit / 9.0;
}
