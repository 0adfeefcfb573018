// What every hook file may use, in surfaces and in probes alike.

// A hook stub returns TEXGL_TODO(value): it flags the fragment, which then renders magenta, so an
// unimplemented hook is visible and harmless. GLSL's sequence operator evaluates both and yields value.
bool texgl_not_implemented = false;
#define TEXGL_TODO(value) (texgl_not_implemented = true, value)
const vec3 TEXGL_SENTINEL = vec3(1.0, 0.0, 1.0);

// Wrap modes, as the scene's `wrap` key names them (GL's REPEAT and CLAMP_TO_EDGE).
const int WRAP_REPEAT = 0;
const int WRAP_CLAMP = 1;

// The scene's wrap mode for the framework's sampling pieces (the plan defines TEXGL_WRAP_CLAMP or _REPEAT).
#ifdef TEXGL_WRAP_CLAMP
const int TEXGL_WRAP = WRAP_CLAMP;
#else
const int TEXGL_WRAP = WRAP_REPEAT;
#endif

const float PI = 3.14159265358979;
