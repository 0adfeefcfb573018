// 04_bump: displacement mapping (slide "Displacement map"): the vertex stage moves each vertex of the (finely
// tessellated) mesh along its normal by the height, so silhouettes and cast shadows change too, unlike a bump map.
// p: the object-space position; n: its unit object-space normal; d: the height there (object units, scale applied).
// The framework samples d (textureLod in the vertex stage) and computes the displaced surface's normal.
vec3 displace(vec3 p, vec3 n, float d) {
    // TODO: move p along n by d.
    return TEXGL_TODO(p);
}
