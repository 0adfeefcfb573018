// 04_bump: Blinn's bump mapping (slide "Bump map"): the normal of the surface displaced by a height field,
// without moving the surface. Everything is in world space; the framework gives the interpolated unit normal N,
// the tangent frame P_u = ∂P/∂u, P_v = ∂P/∂v (framework/geometry/tangents.py: never degenerate) and the height's
// derivatives d_u = ∂d/∂u, d_v = ∂d/∂v (in world units per unit of u and v: from your height_gradients, or
// finite differences on the fly).
// TEXGL_TODO comes from the framework (hook_support.glsl).

// With P' = P + d N, to first order P'_u = P_u + d_u N and P'_v = P_v + d_v N, so
//   P'_u × P'_v = P_u × P_v + d_u (N × P_v) + d_v (P_u × N)       (N × N = 0)
// (the slides' last line has + d_v (N × P_u): the sign of the v term is wrong there). With a = dot(P_u × P_v, N),
// the frame's signed area (P_u × P_v = a N; a < 0 for a left-handed frame: mirrored uvs, a bottom cap):
//   N' = normalize(N + (d_u (N × P_v) + d_v (P_u × N)) / a)
// Pitfalls: a left-handed frame flips the offset (divide by a, not by |P_u × P_v|); normalize the result; a tiny a
// makes the quotient overflow: multiply N by |a| instead of dividing the offset (same direction), both divided by
// the larger of |a| and the offset's largest component (|a| N flushes to 0 when |a| is below 2⁻¹²⁶); a = 0 → N.
// Contract: |P_u|, |P_v| and the slopes' |d_u|, |d_v| (world units) within 1e-15 … 1e15 (or 0 for the slopes), so
// that products of two stay in float32's range; normalize() squares its argument, so divide it by its largest
// component first (a frame of 1e-10 has |a| ~ 1e-20, whose square flushes to 0).
vec3 bump_normal(vec3 N, vec3 P_u, vec3 P_v, float d_u, float d_v) {
    // TODO: the offset d_u (N × P_v) + d_v (P_u × N), the signed area a, then N' (normalised); a = 0 gives N.
    return TEXGL_TODO(N);
}
