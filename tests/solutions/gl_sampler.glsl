// Tests only: GL's own sampler as a "hook", so the Prober can run it on the same inputs as the solution's
// reconstruction hooks. The probe texture's filter and wrap are set by Prober.run(texture_filter=,
// texture_repeat=); it has no mip levels, so texture() reads level 0 with that filter.
vec4 sampler_lookup(sampler2D tex, vec2 st) {
    return texture(tex, st);
}
