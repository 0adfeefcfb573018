// What 05_environment's hooks may use: the six cube faces as one strip texture, and a bilinear lookup in one face.
//
// The capture (framework/features/environment/) stores the six faces one above the other in a single sampler2D,
// in GL's face order (GL 4.6 §8.13, table 8.19): rows [k·w, (k+1)·w) hold face k, k = 0 … 5 for
// +X, −X, +Y, −Y, +Z, −Z, each face with its own (s, t) in [0, 1]² (t = 0 at the face's first row).
const int FACE_POSITIVE_X = 0;
const int FACE_NEGATIVE_X = 1;
const int FACE_POSITIVE_Y = 2;
const int FACE_NEGATIVE_Y = 3;
const int FACE_POSITIVE_Z = 4;
const int FACE_NEGATIVE_Z = 5;

// GL's LINEAR inside face `face` at (s, t), clamped to the face's edge texels (CLAMP_TO_EDGE per face, as a cube
// map without TEXTURE_CUBE_MAP_SEAMLESS): the bilinear footprint never reaches the neighbouring face's rows. Done
// with texelFetch at the face's own texel coordinates u = st·w − ½ (GL 4.6 §8.14.2), rows offset by face·w exactly:
// a normalised y = (face + t)/6 over the strip rounded at the strip's 6w rows, three bits lost (2.7e-6 of the
// values' range on 8×8 faces, 4.4e-5 on 128²), and GL's LINEAR quantises its weights (8 bits on many GPUs).
vec4 texgl_cube_face(sampler2D faces, int face, vec2 st) {
    int w = textureSize(faces, 0).x;  // the strip is (w, 6·w)
    vec2 u = clamp(st, 0.0, 1.0) * float(w) - 0.5;
    vec2 corner = floor(u);
    vec2 a = u - corner;
    ivec2 i0 = clamp(ivec2(corner), ivec2(0), ivec2(w - 1));
    ivec2 i1 = clamp(ivec2(corner) + 1, ivec2(0), ivec2(w - 1));
    int row = clamp(face, 0, 5) * w;
    vec4 bottom = mix(texelFetch(faces, ivec2(i0.x, row + i0.y), 0), texelFetch(faces, ivec2(i1.x, row + i0.y), 0), a.x);
    vec4 top = mix(texelFetch(faces, ivec2(i0.x, row + i1.y), 0), texelFetch(faces, ivec2(i1.x, row + i1.y), 0), a.x);
    return mix(bottom, top, a.y);
}
