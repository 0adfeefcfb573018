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
// map without TEXTURE_CUBE_MAP_SEAMLESS): the bilinear footprint never reaches the neighbouring face's rows.
vec4 texgl_cube_face(sampler2D faces, int face, vec2 st) {
    vec2 size = vec2(textureSize(faces, 0));  // (w, 6·w)
    float w = size.x;
    vec2 inside = clamp(st, vec2(0.5 / w), vec2(1.0 - 0.5 / w));
    return textureLod(faces, vec2(inside.x, (float(clamp(face, 0, 5)) + inside.y) / 6.0), 0.0);
}
