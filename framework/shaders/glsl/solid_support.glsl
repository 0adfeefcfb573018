// 07_solid: what the solid-texture hooks may use, besides hook_support.glsl (WRAP_REPEAT, WRAP_CLAMP, TEXGL_TODO):
// the framework's noise, texgl_noise(p) (noise.glsl), the procedures' numbers, and the scene's
// [objects.material.solid] parameters as uniforms, which the solid unit sets for each object (framework/features/
// solid/unit.py; a probe leaves them at 0). It lives with the shared pieces, where a hook file may include it.
#include "solid/noise.glsl"

const int SOLID_TURBULENCE = 0;
const int SOLID_MARBLE = 1;
const int SOLID_WOOD = 2;
const int SOLID_VOLUME = 3;
const int TEXGL_MAX_OCTAVES = 16;  // turbulence sums at most this many octaves (the scene's limit too)

uniform int u_solid_procedure;     // SOLID_TURBULENCE, SOLID_MARBLE, SOLID_WOOD or SOLID_VOLUME
uniform vec3 u_solid_scale;        // the object-space point is scaled by this before the procedure
uniform float u_solid_octaves;     // the scene's octaves (before any clamping)
uniform float u_solid_frequency;   // marble: radians per unit along x; wood: rings per unit of radius
uniform float u_solid_amplitude;   // how much turbulence bends the stripes or the rings
uniform vec3 u_solid_colour_a;     // the procedure's value 0 …
uniform vec3 u_solid_colour_b;     // … and 1 (linear RGB)
uniform sampler3D u_solid_volume;  // the 3D table (SOLID_VOLUME): its [0, 1]³ spans the object's [−1, 1]³
uniform int u_solid_wrap;          // the volume's wrap mode
