// Tests only: GL's own 3D sampler as a "hook", the peer of sample_volume (the Prober sets the volume's filter and
// wrap: Prober.run(texture_filter="linear", texture_repeat=...)).
vec4 volume_lookup(sampler3D tex, vec3 p) {
    return texture(tex, p);
}
