// 07_solid: the framework's gradient noise, Perlin's improved noise (SIGGRAPH 2002), given to students (the
// README says why): texgl_noise(p) at an object-space point p, a smooth function with values in about [−1, 1],
// zero at every lattice point, of period 256 along each axis (the permutation wraps the cell index mod 256).
// Its float64 peer is autograder/assignments/solid/oracle.py (which reads the table below, so there is one table).
//
// float32: d = p − ⌊p⌋ is exact and the cell index is taken mod 256 in floats (exact for every finite p; int(p)
// is undefined past 2³¹), so texgl_noise(p) is the exact noise of the float32 point p to a few ulps. The point
// itself is what float32 loses: for |p| ≥ 2^e the points are 2^(e−23) apart, so past 2²³ every point is a
// lattice point and the noise is 0 (the README measures this). Past 2³¹ a float32 coordinate is a multiple of 256,
// so the noise along it is the noise at 0: texgl_noise takes 0 there, which also covers ±∞ (turbulence's 2^k·p
// overflowing for |p| ≳ 1e34: the exact product is a multiple of 256 too), where p − ⌊p⌋ would be NaN.

const int TEXGL_PERM[256] = int[256](
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99,
    37, 240, 21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32,
    57, 177, 33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166,
    77, 146, 158, 231, 83, 111, 229, 122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54,
    65, 25, 63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86,
    164, 100, 109, 198, 173, 186, 3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212,
    207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70,
    221, 153, 101, 155, 167, 43, 172, 9, 129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104,
    218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107,
    49, 192, 214, 31, 181, 199, 106, 157, 184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93,
    222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180);

// The mean of |texgl_noise| over its period (measured on 2·10⁶ uniform points, autograder/assignments/solid/oracle.py and
// tests/solid/test_noise.py: 0.2204): what an octave too fine for the pixel averages to, so frequency clamping
// replaces such an octave of turbulence by this value rather than by 0 (which would darken it).
const float TEXGL_NOISE_ABS_MEAN = 0.2204;

int texgl_perm(int i) { return TEXGL_PERM[i & 255]; }

// 6t⁵ − 15t⁴ + 10t³: C² at the cell faces (Perlin 2002), where 3t² − 2t³ was only C¹.
float texgl_fade(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// The dot product of d with one of the 12 cube-edge gradients (16 entries, 4 repeated), chosen by the hash.
float texgl_grad(int hash, vec3 d) {
    int h = hash & 15;
    float u = h < 8 ? d.x : d.y;
    float v = h < 4 ? d.y : (h == 12 || h == 14 ? d.x : d.z);
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

float texgl_noise(vec3 p) {
    p = mix(vec3(0.0), p, lessThan(abs(p), vec3(2147483648.0)));  // a selection (no 0·∞): ±∞ and |p| ≥ 2³¹ → 0
    vec3 c = floor(p);
    vec3 d = p - c;
    ivec3 i = ivec3(c - 256.0 * floor(c / 256.0));  // the cell mod 256, in [0, 255]
    vec3 f = vec3(texgl_fade(d.x), texgl_fade(d.y), texgl_fade(d.z));
    int a = texgl_perm(i.x) + i.y, aa = texgl_perm(a) + i.z, ab = texgl_perm(a + 1) + i.z;
    int b = texgl_perm(i.x + 1) + i.y, ba = texgl_perm(b) + i.z, bb = texgl_perm(b + 1) + i.z;
    float x00 = mix(texgl_grad(texgl_perm(aa), d), texgl_grad(texgl_perm(ba), d - vec3(1, 0, 0)), f.x);
    float x10 = mix(texgl_grad(texgl_perm(ab), d - vec3(0, 1, 0)), texgl_grad(texgl_perm(bb), d - vec3(1, 1, 0)), f.x);
    float x01 = mix(texgl_grad(texgl_perm(aa + 1), d - vec3(0, 0, 1)),
                    texgl_grad(texgl_perm(ba + 1), d - vec3(1, 0, 1)), f.x);
    float x11 = mix(texgl_grad(texgl_perm(ab + 1), d - vec3(0, 1, 1)),
                    texgl_grad(texgl_perm(bb + 1), d - vec3(1, 1, 1)), f.x);
    return mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
}
