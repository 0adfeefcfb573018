"""Mutant suite: typical mistakes applied to a copy of the solutions; each must fail a test with a message
that points at it. The kill rate per assignment is printed (pytest -s) and asserted to be 100 %."""

from __future__ import annotations

import pytest

from framework.hooks import SOLUTIONS

pytestmark = pytest.mark.gl

# (assignment, mutant, old text, new text, what a failing message must say)
MUTANTS = [
    ("01_mapping", "y<0 branch ignored", "p.y >= 0.0 ? a : 1.0 - a", "a", "the y < 0 branch"),
    ("01_mapping", "y<0 branch inverted", "p.y >= 0.0 ? a : 1.0 - a", "p.y < 0.0 ? a : 1.0 - a", "the y < 0 branch"),
    ("01_mapping", "forgotten normalisation (x, not x/r)", "clamp(p.x / r, -1.0, 1.0)", "clamp(p.x, -1.0, 1.0)",
     "forgotten normalisation"),
    ("01_mapping", "axis not guarded (NaN)", "float c = r > 0.0 ? clamp(p.x / r, -1.0, 1.0) : 1.0;",
     "float c = p.x / r;", "on the axis"),
    ("01_mapping", "cylinder v = z/2", "return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);",
     "return vec2(p.y >= 0.0 ? a : 1.0 - a, p.z * 0.5);", "v = (z + 1)/2"),
    ("01_mapping", "atan: negative half not moved", "u < 0.0 ? u + 1.0 : u", "u", "add one turn"),
    ("01_mapping", "atan(y/x), half the circle", "atan(p.y, p.x)", "atan(p.y / p.x)", "cylinder_uv_atan"),
    ("01_mapping", "sphere v = acos(z), not normalised", "atan(length(p.xy), p.z)", "acos(clamp(p.z, -1.0, 1.0))",
     "arccos(z/r)"),
    ("01_mapping", "sphere v upside down", "theta / PI", "1.0 - theta / PI", "sphere_uv"),
    ("01_mapping", "planar u and v swapped", "return (p.xy + 1.0) * 0.5;", "return (p.yx + 1.0) * 0.5;",
     "u = (x + 1)/2 from x"),
    ("01_mapping", "tiling: C's fmod (trunc) for negatives", "ivec2(mod(floor(uv * s * size), size))",
     "ivec2(floor(uv * s * size - size * trunc(uv * s * size / size)))", "the modulo must be positive"),
    ("01_mapping", "tiling: integer % for negatives", "ivec2(mod(floor(uv * s * size), size))",
     "ivec2(floor(uv * s * size)) % n", "the modulo must be positive"),
    ("01_mapping", "tiling: s forgotten", "floor(uv * s * size)", "floor(uv * size)", "tile_index"),
    ("02_reconstruction", "half a texel off (no −½)", "vec2 u = st * vec2(n) - 0.5;", "vec2 u = st * vec2(n);",
     "half integers"),
    ("02_reconstruction", "Hermite weights not eased", "if (hermite) a = a * a * (3.0 - 2.0 * a);", "",
     "Hermite eases"),
    ("02_reconstruction", "repeat by integer %", "return ivec2(mod(vec2(i), vec2(n)));", "return i % n;",
     "positive modulo"),
    ("02_reconstruction", "wrap modes swapped", "if (mode == WRAP_CLAMP)", "if (mode == WRAP_REPEAT)", "clamp"),
    ("02_reconstruction", "clamp missing", "if (mode == WRAP_CLAMP) return clamp(i, ivec2(0), n - 1);", "",
     "clamp: i clamped"),
    ("02_reconstruction", "clamp one past the edge", "clamp(i, ivec2(0), n - 1)", "clamp(i, ivec2(0), n)",
     "clamp: i clamped"),
    ("02_reconstruction", "nearest rounds instead of floor", "ivec2(floor(st * vec2(n)))", "ivec2(round(st * vec2(n)))",
     "(⌊u⌋, ⌊v⌋)"),
    ("02_reconstruction", "nearest not wrapped", "wrap_texel(ivec2(floor(st * vec2(n))), n, wrap)",
     "ivec2(floor(st * vec2(n)))", "wrap_texel"),
    ("02_reconstruction", "bilinear α and β swapped", "mix(mix(c00, c10, a.x), mix(c01, c11, a.x), a.y)",
     "mix(mix(c00, c10, a.y), mix(c01, c11, a.y), a.x)", "α = frac(u − ½)"),
    ("02_reconstruction", "slides' corner weight (frac u, not u − ½) with floor(u − ½)", "vec2 a = u - corner;",
     "vec2 a = fract(u + 0.5);", "half integers"),
    ("02_reconstruction", "Hermite eased the wrong way", "a * a * (3.0 - 2.0 * a)", "a * (2.0 - a)", "Hermite eases"),
]
FILE = {"01_mapping": "mapping.glsl", "02_reconstruction": "reconstruction.glsl"}

# 03_prefiltering's mutants are in tests/prefiltering/test_mutants.py (public tests alone must kill them).
KILLS: dict[str, list[bool]] = {}
ALL = [(a, name, FILE[a], old, new, says) for a, name, old, new, says in MUTANTS]


@pytest.mark.parametrize("assignment,name,file,old,new,says", ALL, ids=[m[1] for m in ALL])
def test_mutant_is_killed(graded, assignment, name, file, old, new, says):
    text = (SOLUTIONS / assignment / file).read_text()
    assert text.count(old) >= 1, f"the mutation no longer applies: {old!r}"
    r = graded(assignment, files={file: text.replace(old, new)})
    failed = [o for o in r.outcomes if o.status in ("failed", "error")]
    pointed = [o for o in failed if says in o.message]
    KILLS.setdefault(assignment, []).append(bool(pointed))
    assert failed, f"mutant {name!r} survived: every test passed"
    assert pointed, f"mutant {name!r} failed {[o.nodeid for o in failed]}, but no message says {says!r}:\n" + \
        "\n".join(o.message for o in failed)


def test_kill_rate_printed():
    """Runs after the mutants (file order): the kill rate per assignment."""
    for assignment, kills in sorted(KILLS.items()):
        print(f"\nkill rate {assignment}: {sum(kills)}/{len(kills)} ({100 * sum(kills) / len(kills):.0f} %)")
