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
    // BEGIN SOLUTION
    // TODO: one formula per kind; mind sinc(0) and the support's edge.
    // STUB: return TEXGL_TODO(0.0);
    if (kind == FILTER_BOX) return max(abs(d.x), abs(d.y)) <= radius ? 1.0 : 0.0;
    float r = length(d);
    if (kind == FILTER_TENT) return max(0.0, 1.0 - r / radius);
    if (kind == FILTER_GAUSSIAN) {
        float sigma = radius / 3.0;
        return r <= radius ? exp(-r * r / (2.0 * sigma * sigma)) : 0.0;
    }
    vec2 x = PI * d;
    vec2 y = x / radius;
    vec2 sinc_x = vec2(x.x == 0.0 ? 1.0 : sin(x.x) / x.x, x.y == 0.0 ? 1.0 : sin(x.y) / x.y);
    vec2 sinc_y = vec2(y.x == 0.0 ? 1.0 : sin(y.x) / y.x, y.y == 0.0 ? 1.0 : sin(y.y) / y.y);
    vec2 l = mix(vec2(0.0), sinc_x * sinc_y, lessThan(abs(d), vec2(radius)));
    return l.x * l.y;
    // END SOLUTION
}

// One output pixel from the samples around it: every sample s of every pixel q near `pixel`, at window position
// q + position_s, weighs w_s = filter_weight(q + position_s − centre, radius, kind), centre = pixel + ½; the
// colour is Σ w_s·colour_s / Σ w_s (normalised per pixel: near the image's border, and with any pattern, the
// weights present add up to 1), clamped to 0 or more (Lanczos's negative lobes may undershoot; HDR stays), alpha 1.
// A filter reaches samples up to `radius` away: pixels q with |q − pixel| ≤ ⌊radius + ½⌋ on each axis.
// No weight at all (Σ w_s = 0): black.
vec4 resolve_pixel(sampler2D samples, ivec2 pixel, float radius, int kind) {
    // BEGIN SOLUTION
    // TODO: loop over the neighbouring pixels and their samples (texgl_aa_sample), accumulate, normalise.
    // STUB: return TEXGL_TODO(vec4(0.0));
    int reach = int(floor(radius + 0.5));
    int count = texgl_aa_max_count(samples);
    vec2 centre = vec2(pixel) + 0.5;
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            ivec2 q = pixel + ivec2(dx, dy);
            for (int k = 0; k < count; ++k) {
                vec2 position;
                vec3 colour;
                if (!texgl_aa_sample(samples, q, k, position, colour)) continue;
                float w = filter_weight(vec2(q) + position - centre, radius, kind);
                sum += w * colour;
                total += w;
            }
        }
    }
    return vec4(total != 0.0 ? max(sum / total, vec3(0.0)) : vec3(0.0), 1.0);
    // END SOLUTION
}

// Adaptive supersampling ("Échantillonnage adaptatif"): `pixel` holds the level-`level` grid, m × m samples at the
// centres of its strata (m = 2^level; sample (i, j) is k = j·m + i, at ((i + ½)/m, (j + ½)/m)). Subdivide (return
// level + 1) when two adjacent samples differ by more than `threshold` in some channel (the largest of |Δr|, |Δg|,
// |Δb|), unless level is already max_level; otherwise return level (the pixel is done). Adjacent: horizontally,
// (i, j) and (i + 1, j) for i from −1 to m − 1, and vertically, (i, j) and (i, j + 1) for j from −1 to m − 1, where
// row and column −1 and m are the neighbouring pixels' nearest samples (texgl_aa_grid_sample): an edge that passes
// between the pixel's own samples is caught by its neighbours'.
int adaptive_level(sampler2D samples, ivec2 pixel, int level, float threshold, int max_level) {
    // BEGIN SOLUTION
    // TODO: compare every horizontal and every vertical pair of adjacent samples (borders included); stop at max_level.
    // STUB: return TEXGL_TODO(level);
    if (level >= max_level) return level;
    int m = 1 << level;
    for (int a = -1; a < m; ++a) {
        for (int b = 0; b < m; ++b) {
            vec3 c0, c1;
            if (texgl_aa_grid_sample(samples, pixel, level, a, b, c0)
                && texgl_aa_grid_sample(samples, pixel, level, a + 1, b, c1)
                && any(greaterThan(abs(c1 - c0), vec3(threshold)))) return level + 1;  // horizontal pair
            if (texgl_aa_grid_sample(samples, pixel, level, b, a, c0)
                && texgl_aa_grid_sample(samples, pixel, level, b, a + 1, c1)
                && any(greaterThan(abs(c1 - c0), vec3(threshold)))) return level + 1;  // vertical pair
        }
    }
    return level;
    // END SOLUTION
}
