"""Every legal implementation keeps its points: correct variants of each 07_solid hook, written from the README's
contracts with other legal arithmetic, all in one submission, get full marks on every test, public and hidden."""

from __future__ import annotations

import pytest

from solid_files import edited  # beside this file

pytestmark = pytest.mark.gl

LOOP = """    float sum = 0.0;
    for (int k = 0; k < TEXGL_MAX_OCTAVES && float(k) < octaves; ++k) {
        float f = exp2(float(k));
        float near = clamp(kept - float(k), 0.0, 1.0);  // the part of octave k the pixel can show
        float far = clamp(octaves - float(k), 0.0, 1.0) - near;  // the part it averages away
        float n = near > 0.0 ? abs(texgl_noise(f * p)) : 0.0;
        sum += (near * n + far * TEXGL_NOISE_ABS_MEAN) / f;
    }
    return sum;"""
TRILINEAR = """    vec4 sum = vec4(0.0);
    for (int c = 0; c < 8; ++c) {
        ivec3 o = ivec3(c & 1, (c >> 1) & 1, c >> 2);
        ivec3 i = i0 + o;  // in [−1, n] after the wrap of p above
        ivec3 j = wrap == WRAP_CLAMP ? clamp(i, ivec3(0), n - 1) : (i + n) % n;
        vec3 w = mix(1.0 - a, a, vec3(o));
        sum += w.x * w.y * w.z * texelFetch(tex, j, 0);
    }
    return sum;"""
# Two bilinear blends (z = i0.z and i0.z + 1), then a mix by the z weight; the indices wrapped by a helper.
LERPS = """    ivec3 i1 = i0 + 1;
    ivec3 lo = wrap == WRAP_CLAMP ? clamp(i0, ivec3(0), n - 1) : (i0 + n) % n;
    ivec3 hi = wrap == WRAP_CLAMP ? clamp(i1, ivec3(0), n - 1) : i1 % n;
    vec4 c[2];
    for (int z = 0; z < 2; ++z) {
        int k = z == 0 ? lo.z : hi.z;
        vec4 bottom = mix(texelFetch(tex, ivec3(lo.x, lo.y, k), 0), texelFetch(tex, ivec3(hi.x, lo.y, k), 0), a.x);
        vec4 top = mix(texelFetch(tex, ivec3(lo.x, hi.y, k), 0), texelFetch(tex, ivec3(hi.x, hi.y, k), 0), a.x);
        c[z] = mix(bottom, top, a.y);
    }
    return mix(c[0], c[1], a.z);"""
VARIANTS: list[tuple[str, str]] = [
    # object_point: the inverse of the 3×3 part applied after removing the translation
    ("return (inverse(model) * vec4(world_pos, 1.0)).xyz;",
     "return inverse(mat3(model)) * (world_pos - model[3].xyz);"),
    # turbulence: the frequency doubled in the loop, the shown part and the mean apart, every octave evaluated
    (LOOP, """    float shown = 0.0, mean = 0.0, f = 1.0;
    for (int k = 0; k < TEXGL_MAX_OCTAVES; ++k) {
        float all = clamp(octaves - float(k), 0.0, 1.0);
        float near = min(clamp(kept - float(k), 0.0, 1.0), all);
        shown += near * abs(texgl_noise(f * p)) / f;
        mean += (all - near) / f;
        f += f;
    }
    return shown + TEXGL_NOISE_ABS_MEAN * mean;"""),
    # octave_limit: log2 of 1/w, w from the squared lengths
    ("float w = max(length(dpdx), length(dpdy));\n    return clamp(-log2(w), 0.0, octaves);",
     "float w = sqrt(max(dot(dpdx, dpdx), dot(dpdy, dpdy)));\n    return min(max(log2(1.0 / w), 0.0), octaves);"),
    ("return 0.5 + 0.5 * sin(frequency * p.x + amplitude * turbulence(p, octaves, kept));",
     "float s = sin(frequency * p.x + amplitude * turbulence(p, octaves, kept));\n    return 0.5 * (s + 1.0);"),
    ("return fract(rings * length(p.xy) + amplitude * turbulence(p, octaves, kept));",
     "float x = rings * sqrt(p.x * p.x + p.y * p.y) + amplitude * turbulence(p, octaves, kept);\n"
     "    return x - floor(x);"),
    (TRILINEAR, LERPS),
]


def test_correct_variants_get_full_marks(grade_07, tmp_path):
    result = grade_07(edited(tmp_path / "hooks", VARIANTS))
    bad = [f"{o.nodeid.split('::')[-1]}: {o.message[:400]}" for o in result.outcomes if o.status != "passed"]
    assert not bad, "a correct variant lost points:\n" + "\n".join(bad)
    assert result.score == result.max_score
