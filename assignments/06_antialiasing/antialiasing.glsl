// 06_antialiasing: reconstruction filters, the resolve, and adaptive supersampling (slides "Filtrage de pixels
// adjacents", "Filtres", "Filtre idéal", "Échantillonnage adaptatif").
//
// Distances are in pixels. The framework shades the scene at sub-pixel positions (patterns.py) and keeps every
// sample; your resolve turns them into pixels. Framework-provided (antialiasing_support.glsl): FILTER_BOX,
// FILTER_TENT, FILTER_GAUSSIAN, FILTER_LANCZOS, texgl_aa_image_size, texgl_aa_max_count, texgl_aa_sample,
// texgl_aa_level, texgl_aa_grid_sample; from
// hook_support.glsl: PI, TEXGL_TODO.
#include "antialiasing_support.glsl"

// The filter's weight at offset d from the pixel's centre, for a filter of support `radius` (> 0): 0 beyond it.
//   box:      1 where max(|d.x|, |d.y|) ≤ radius (a square: radius ½ is the pixel itself, "filtre boîte");
//   tent:     max(0, 1 − |d| / radius), the cone of the slides' "filtre linéaire à base circulaire";
//   gaussian: exp(−|d|² / (2σ²)) with σ = radius / 3, where |d| ≤ radius (cut at 3σ);
//   lanczos:  L(d.x)·L(d.y), L(x) = sinc(x)·sinc(x / radius) where |x| < radius, sinc(x) = sin(πx)/(πx),
//             sinc(0) = 1: the ideal filter's sinc windowed by its own central lobe stretched to the support.
// The resolve normalises, so no filter needs a constant factor. Lanczos has negative lobes.
float filter_weight(vec2 d, float radius, int kind) {
    // TODO: one formula per kind; mind sinc(0) and the support's edge.
    return TEXGL_TODO(0.0);
}

// One output pixel from the samples around it: every sample s of every pixel q near `pixel`, at window position
// q + position_s, weighs w_s = filter_weight(q + position_s − centre, radius, kind), centre = pixel + ½; the
// colour is Σ w_s·colour_s / Σ w_s (normalised per pixel: near the image's border, and with any pattern, the
// weights present add up to 1), clamped to 0 or more (Lanczos's negative lobes may undershoot; HDR stays), alpha 1.
// A filter reaches samples up to `radius` away: pixels q with |q − pixel| ≤ ⌊radius + ½⌋ on each axis.
// No weight at all (Σ w_s = 0): black.
vec4 resolve_pixel(sampler2D samples, ivec2 pixel, float radius, int kind) {
    // TODO: loop over the neighbouring pixels and their samples (texgl_aa_sample), accumulate, normalise.
    return TEXGL_TODO(vec4(0.0));
}

// Adaptive supersampling ("Échantillonnage adaptatif"): `pixel` holds the level-`level` grid, m × m samples at the
// centres of its strata (m = 2^level; sample (i, j) is k = j·m + i, at ((i + ½)/m, (j + ½)/m)). Subdivide (return
// level + 1) when two adjacent samples differ by more than `threshold` in some channel (the largest of |Δr|, |Δg|,
// |Δb|), unless level is already max_level; otherwise return level (the pixel is done). Adjacent: horizontally,
// (i, j) and (i + 1, j) for i from −1 to m − 1, and vertically, (i, j) and (i, j + 1) for j from −1 to m − 1, where
// row and column −1 and m are the neighbouring pixels' nearest samples (texgl_aa_grid_sample): an edge that passes
// between the pixel's own samples is caught by its neighbours'.
int adaptive_level(sampler2D samples, ivec2 pixel, int level, float threshold, int max_level) {
    // TODO: compare every horizontal and every vertical pair of adjacent samples (borders included); stop at max_level.
    return TEXGL_TODO(level);
}
