// What every hook file may use, in surfaces and in probes alike.

// A hook stub returns TEXGL_TODO(value): it flags the fragment, which then renders magenta, so an
// unimplemented hook is visible and harmless. GLSL's sequence operator evaluates both and yields value.
bool texgl_not_implemented = false;
#define TEXGL_TODO(value) (texgl_not_implemented = true, value)
const vec3 TEXGL_SENTINEL = vec3(1.0, 0.0, 1.0);

// Every loop of a hook file runs through texgl_loop (framework/shaders/loop_guard.py wraps its conditions): at
// most TEXGL_LOOP_BUDGET iterations in all per invocation, half of llvmpipe's silent cap of 65535 per loop
// (past which it ends a loop without a word); past the budget the loops end and texgl_over_budget flags the
// call, which the grader reports as timed out, never as a result.
const int TEXGL_LOOP_BUDGET = 32768;
int texgl_loop_count = 0;
bool texgl_over_budget = false;
bool texgl_loop(bool go) {
    if (!go) return false;
    texgl_loop_count += 1;
    if (texgl_loop_count > TEXGL_LOOP_BUDGET) {
        texgl_over_budget = true;
        return false;
    }
    return true;
}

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
