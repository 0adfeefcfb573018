// Probe: one hook call per texel of the output, on arguments read from float textures, so a hook can be
// checked alone against its oracle. The caller defines TEXGL_PROBE_CALL, the call itself, for example
//   cylinder_uv(texgl_arg(0).xyz)
uniform sampler2D u_arg0, u_arg1, u_arg2, u_arg3;
uniform sampler2D u_probe_texture;  // for hooks that take a texture
uniform usampler2D u_probe_sat_lo, u_probe_sat_hi;  // an integer texture: its low and high 32-bit words (03's summed-area table)
uniform sampler3D u_probe_volume;  // a volume (07's 3D table texture)
layout(location = 0) out vec4 probe_value;
layout(location = 1) out vec4 probe_flags;

vec4 texgl_arg(int k) {
    ivec2 p = ivec2(gl_FragCoord.xy);
    return k == 0 ? texelFetch(u_arg0, p, 0) : k == 1 ? texelFetch(u_arg1, p, 0)
         : k == 2 ? texelFetch(u_arg2, p, 0) : texelFetch(u_arg3, p, 0);
}

// A hook that answers through out parameters (seamless_gradients) is called with these, then read back:
//   (seamless_gradients(texgl_arg(0).xy, texgl_ret0.xy, texgl_ret1.xy), vec4(texgl_ret0.xy, texgl_ret1.xy))
vec4 texgl_ret0, texgl_ret1;

// Every hook's result type, widened to vec4.
vec4 texgl_out(float r) { return vec4(r, 0.0, 0.0, 0.0); }
vec4 texgl_out(vec2 r) { return vec4(r, 0.0, 0.0); }
vec4 texgl_out(vec3 r) { return vec4(r, 0.0); }
vec4 texgl_out(vec4 r) { return r; }
vec4 texgl_out(int r) { return vec4(float(r), 0.0, 0.0, 0.0); }
vec4 texgl_out(ivec2 r) { return vec4(vec2(r), 0.0, 0.0); }

void main() {
    probe_value = texgl_out(TEXGL_PROBE_CALL);
    probe_flags = vec4(texgl_not_implemented ? 1.0 : 0.0, texgl_over_budget ? 1.0 : 0.0, 0.0, 0.0);
}
