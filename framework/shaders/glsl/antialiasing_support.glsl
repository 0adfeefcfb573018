// Framework-provided for 06_antialiasing (its hook file includes this): the filters' names, and how to read the
// samples the accumulation passes shaded.
//
// `samples` is the framework's sample store: for each pixel of the W×H image, up to texgl_aa_max_count(samples)
// samples, each a sub-pixel position in [0, 1)² of its pixel (x right, y up: GL's window coordinates) and the
// linear RGB colour shaded there. Layout (framework/features/antialiasing/store.py writes it): row 0 texel 0 holds
// (W, H, n, L); rows 1 … L hold the positions of each sample grid (row 1 + ℓ, texel k: (x, y) of sample k of grid
// ℓ); then an n×n mosaic of W×H blocks, block k = (k mod n, k div n) holding sample k of every pixel: rgb, and in
// alpha 1 + ℓ, the grid its position comes from (0: the pixel has no sample k).

const int FILTER_BOX = 0;       // the scene's filter = "box"
const int FILTER_TENT = 1;      // "tent"
const int FILTER_GAUSSIAN = 2;  // "gaussian"
const int FILTER_LANCZOS = 3;   // "lanczos"

vec4 texgl_aa_header(sampler2D samples) { return texelFetch(samples, ivec2(0, 0), 0); }

// (W, H): the image's size in pixels.
ivec2 texgl_aa_image_size(sampler2D samples) { return ivec2(texgl_aa_header(samples).xy); }

// The most samples a pixel may have (n²): sample indices run from 0 to this − 1.
int texgl_aa_max_count(sampler2D samples) {
    int n = int(texgl_aa_header(samples).z);
    return n * n;
}

// The k-th sample of `pixel`: false when there is none (k beyond the pixel's samples, or a pixel outside the
// image); else its position in the pixel ([0, 1)², add vec2(pixel) for window coordinates) and its colour.
bool texgl_aa_sample(sampler2D samples, ivec2 pixel, int k, out vec2 position, out vec3 colour) {
    vec4 head = texgl_aa_header(samples);
    ivec2 size = ivec2(head.xy);
    int n = int(head.z);
    position = vec2(0.0);
    colour = vec3(0.0);
    if (any(lessThan(pixel, ivec2(0))) || any(greaterThanEqual(pixel, size)) || k < 0 || k >= n * n) return false;
    vec4 texel = texelFetch(samples, ivec2(k % n, k / n) * size + pixel + ivec2(0, 1 + int(head.w)), 0);
    if (texel.a < 0.5) return false;
    position = texelFetch(samples, ivec2(k, int(texel.a + 0.5)), 0).xy;
    colour = texel.rgb;
    return true;
}

// The grid of `pixel`'s samples: in adaptive supersampling its level (2^level × 2^level samples at the strata's
// centres, sample k = j·2^level + i); −1 outside the image.
int texgl_aa_level(sampler2D samples, ivec2 pixel) {
    vec4 head = texgl_aa_header(samples);
    if (any(lessThan(pixel, ivec2(0))) || any(greaterThanEqual(pixel, ivec2(head.xy)))) return -1;
    return int(texelFetch(samples, pixel + ivec2(0, 1 + int(head.w)), 0).a + 0.5) - 1;
}

// Sample (i, j) of `pixel`'s grid of side m = 2^level, for i, j in [−1, m]: inside the grid its own sample; on the
// row or column just outside it, the adjacent pixel's nearest sample (that pixel's grid may be finer or coarser):
// i = −1 the left pixel's last column, i = m the right pixel's first, j = −1 the lower pixel's last row, j = m the
// upper pixel's first. False where there is none (outside the image, or a corner (−1 or m on both axes)).
bool texgl_aa_grid_sample(sampler2D samples, ivec2 pixel, int level, int i, int j, out vec3 colour) {
    int m = 1 << level;
    colour = vec3(0.0);
    bool out_i = i < 0 || i >= m, out_j = j < 0 || j >= m;
    if (out_i && out_j) return false;
    vec2 position;
    if (!out_i && !out_j) return texgl_aa_sample(samples, pixel, j * m + i, position, colour);
    ivec2 q = pixel + ivec2(i < 0 ? -1 : (i >= m ? 1 : 0), j < 0 ? -1 : (j >= m ? 1 : 0));
    int level_q = texgl_aa_level(samples, q);
    if (level_q < 0) return false;
    int mq = 1 << level_q;
    int iq = i < 0 ? mq - 1 : (i >= m ? 0 : ((2 * i + 1) * mq) / (2 * m));  // ⌊(i + ½)·mq/m⌋
    int jq = j < 0 ? mq - 1 : (j >= m ? 0 : ((2 * j + 1) * mq) / (2 * m));
    return texgl_aa_sample(samples, q, jq * mq + iq, position, colour);
}
