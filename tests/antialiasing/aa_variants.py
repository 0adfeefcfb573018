"""Correct variants and mutants of the 06_antialiasing solution, as edits of its text (each old text must occur
once: the solution changed otherwise). Variants: other stratum orders, other random calls, the grid by linspace,
the resolve normalised in another order or visiting more pixels, the filters written otherwise. Mutants: the
issue's list and a few more, each with a phrase its failing message must contain."""

from __future__ import annotations

from pathlib import Path

from benchmarks.hint_precision import NEUTRAL
from framework.hooks import SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "06_antialiasing"
G, P = "antialiasing.glsl", "patterns.py"
FILES = (G, P)

RESOLVE_RETURN = "return vec4(total != 0.0 ? max(sum / total, vec3(0.0)) : vec3(0.0), 1.0);"
JITTER = "jitter = generator.random((pixels, n * n, 2))"
TENT = "if (kind == FILTER_TENT) return max(0.0, 1.0 - r / radius);"
GAUSS = "return r <= radius ? exp(-r * r / (2.0 * sigma * sigma)) : 0.0;"
MAX_LEVEL = "if (level >= max_level) return level;"
VERTICAL = """
            if (texgl_aa_grid_sample(samples, pixel, level, b, a, c0)
                && texgl_aa_grid_sample(samples, pixel, level, b, a + 1, c1)
                && any(greaterThan(abs(c1 - c0), vec3(threshold)))) return level + 1;  // vertical pair"""
ACCUMULATE = """                float w = filter_weight(vec2(q) + position - centre, radius, kind);
                sum += w * colour;
                total += w;"""

# name: (file, [(old, new)])
VARIANTS: dict[str, tuple[str, list[tuple[str, str]]]] = {
    "jittered, strata in column order": (P, [("    x, y = np.meshgrid(i, i)\n    corner",
                                              "    y, x = np.meshgrid(i, i)\n    corner")]),
    "jittered by rng.uniform, pixel by pixel": (P, [(JITTER, "jitter = np.stack([generator.uniform(0.0, 1.0, (n * n, 2)) "
                                                             "for _ in range(pixels)])")]),
    "random by rng.uniform": (P, [("return np.random.default_rng(seed).random((pixels, count, 2))",
                                   "return np.random.default_rng(seed).uniform(0.0, 1.0, (pixels, count, 2))")]),
    "regular by linspace": (P, [("    c = (np.arange(n) + 0.5) / n\n    x, y = np.meshgrid(c, c)\n    grid",
                                 "    c = np.linspace(0.5 / n, 1.0 - 0.5 / n, n)\n    y, x = np.meshgrid(c, c)\n"
                                 "    grid")]),
    "resolve: weights normalised first, then summed": (G, [(ACCUMULATE, """                total += filter_weight(vec2(q) + position - centre, radius, kind);"""),
        (RESOLVE_RETURN, """if (total == 0.0) return vec4(0.0, 0.0, 0.0, 1.0);
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            ivec2 q = pixel + ivec2(dx, dy);
            for (int k = 0; k < count; ++k) {
                vec2 position;
                vec3 colour;
                if (!texgl_aa_sample(samples, q, k, position, colour)) continue;
                sum += filter_weight(vec2(q) + position - centre, radius, kind) / total * colour;
            }
        }
    }
    return vec4(max(sum, vec3(0.0)), 1.0);""")]),
    "resolve: one pixel further than needed": (G, [("int reach = int(floor(radius + 0.5));",
                                                   "int reach = int(ceil(radius)) + 1;")]),
    "tent by clamp": (G, [(TENT, "if (kind == FILTER_TENT) return clamp(1.0 - r / radius, 0.0, 1.0);")]),
    "Gaussian with 9|d|²/(2r²)": (G, [(GAUSS, "return r <= radius ? exp(-4.5 * r * r / (radius * radius)) : 0.0;")]),
    "adaptive: pairs from the other end": (G, [("for (int a = -1; a < m; ++a) {\n        for (int b = 0; b < m; ++b) {",
                                                "for (int a = m - 1; a >= -1; --a) {\n        for (int b = m - 1; b >= 0; "
                                                "--b) {")]),
}

# name: (file, [(old, new)], a phrase the failing message must contain)
MUTANTS: dict[str, tuple[str, list[tuple[str, str]], str]] = {
    "jitter outside its stratum": (P, [(JITTER, "jitter = generator.random((pixels, n * n, 2)) * 2.0")],
                                   "stratification"),
    "the same jitter in every pixel": (P, [(JITTER, "jitter = np.broadcast_to(generator.random((n * n, 2)), (pixels, n * n, 2))")],
                                       "same pattern in every pixel"),
    "one offset shared by every stratum of a pixel": (P, [(JITTER, "jitter = generator.random((pixels, 1, 2))")],
                                                      "independence between the samples of one pixel"),
    "regular grid at the strata's corners": (P, [("    c = (np.arange(n) + 0.5) / n", "    c = np.arange(n) / n")],
                                             "stratum centres"),
    "random samples stratified (jitter)": (P, [(
        "return np.random.default_rng(seed).random((pixels, count, 2))",
        "u = np.random.default_rng(seed).random((pixels, count, 2))\n    return (np.arange(count)[None, :, None] "
        "+ u) / count")], "of the sample's index"),
    "filter weights not normalised": (G, [(RESOLVE_RETURN, "return vec4(max(sum, vec3(0.0)), 1.0);")],
                                      "not normalised"),
    "resolve: the pixel's own samples only": (G, [("int reach = int(floor(radius + 0.5));", "int reach = 0;")],
                                              "own samples"),
    "resolve divided by the number of samples": (G, [("                total += w;", "                total += 1.0;")],
                                                 "number of samples"),
    "tent of the wrong radius": (G, [(TENT, "if (kind == FILTER_TENT) return max(0.0, 1.0 - r / (2.0 * radius));")],
                                 "tent's radius is wrong"),
    "tent squared": (G, [(TENT, "if (kind == FILTER_TENT) return pow(max(0.0, 1.0 - r / radius), 2.0);")],
                     NEUTRAL),  # not in the judge's list: a neutral hint
    "Gaussian with σ for σ²": (G, [(GAUSS, "return r <= radius ? exp(-r * r / (2.0 * sigma)) : 0.0;")],
                               "2σ instead of 2σ²"),
    "box as a disc": (G, [("if (kind == FILTER_BOX) return max(abs(d.x), abs(d.y)) <= radius ? 1.0 : 0.0;",
                           "if (kind == FILTER_BOX) return length(d) <= radius ? 1.0 : 0.0;")], "not the disc"),
    "adaptive without its maximum level": (G, [(MAX_LEVEL, "")], "maximum level is not enforced"),
    "adaptive comparing only horizontal neighbours": (G, [(VERTICAL, "")], "only horizontal neighbours"),
    "adaptive without the neighbouring pixels": (G, [("texgl_aa_grid_sample(samples, pixel, level, a, b, c0)",
                                                      "a >= 0 && texgl_aa_grid_sample(samples, pixel, level, a, b, c0)"),
                                                     ("texgl_aa_grid_sample(samples, pixel, level, a + 1, b, c1)",
                                                      "a + 1 < m && texgl_aa_grid_sample(samples, pixel, level, a + 1, "
                                                      "b, c1)"),
                                                     ("texgl_aa_grid_sample(samples, pixel, level, b, a, c0)",
                                                      "a >= 0 && texgl_aa_grid_sample(samples, pixel, level, b, a, c0)"),
                                                     ("texgl_aa_grid_sample(samples, pixel, level, b, a + 1, c1)",
                                                      "a + 1 < m && texgl_aa_grid_sample(samples, pixel, level, b, "
                                                      "a + 1, c1)")],
                                                    "neighbouring pixels' samples are not compared"),
    # wrong only at an end of the contract or on a tie it decides (issue 18): the input class is named
    "random capped at 64 samples": (P, [("return np.random.default_rng(seed).random((pixels, count, 2))",
                                         "return np.random.default_rng(seed).random((pixels, min(count, 64), 2))")],
                                    "the pattern's shape"),
    "box without its edge (<, not ≤)": (G, [("max(abs(d.x), abs(d.y)) <= radius ? 1.0 : 0.0;",
                                             "max(abs(d.x), abs(d.y)) < radius ? 1.0 : 0.0;")],
                                        "box at the support's edge"),
    "resolve: a reach of ⌊radius⌋": (G, [("int reach = int(floor(radius + 0.5));", "int reach = int(radius);")],
                                     "box inside"),
    "adaptive subdividing at a tie (≥)": (G, [(f"any(greaterThan(abs(c1 - c0), vec3(threshold)))) return level + 1;  // {s}",
                                               f"any(greaterThanEqual(abs(c1 - c0), vec3(threshold)))) return level + 1;  // {s}")
                                              for s in ("horizontal", "vertical")], "a difference equals threshold"),
    "adaptive comparing the red channel only": (G, [(f"any(greaterThan(abs(c1 - c0), vec3(threshold)))) return level + 1;  // {s}",
                                                     f"any(greaterThan(abs(c1 - c0).rrr, vec3(threshold)))) return level + 1;  // {s}")
                                                    for s in ("horizontal", "vertical")], "neighbours differ"),
    # last of its family: the box's edge mutant (4th of the weights) changes the resolve's box rows too, so it shares
    # a submission with the resolve's reach mutant (box rows wrong either way), not with this one
    "resolve: no clamp of negative lobes": (G, [(RESOLVE_RETURN,
                                                 "return vec4(total != 0.0 ? sum / total : vec3(0.0), 1.0);")],
                                            "not clamped"),
}

# Which public tests judge a mutant or a variant, by family; one of each family shares a submission (a probe calls
# one hook; resolve_pixel calls filter_weight: groups() keeps their mutants apart).
FAMILIES = {"patterns": ("test_regular_pattern", "test_jittered_pattern", "test_random_pattern", "test_pattern_seeded"),
            "weights": ("test_filter_weight",), "resolve": ("test_resolve_pixel",), "adaptive": ("test_adaptive_level",)}
WEIGHT_EDITS = ("tent", "Gaussian", "box")  # names that start so edit filter_weight


def family(name: str) -> str:
    file = (MUTANTS.get(name) or VARIANTS[name])[0]
    if file == P:
        return "patterns"
    if name.startswith("adaptive"):
        return "adaptive"
    return "weights" if name.startswith(WEIGHT_EDITS) else "resolve"


def groups(names) -> list[list[str]]:
    """Submissions of at most one of `names` per family: the k-th of every family in submission k. A weight's and a
    resolve's mutant never share one: resolve_pixel calls filter_weight, and two mistakes in one output are
    explained by neither (the judge then names none)."""
    by_family: dict[str, list[str]] = {}
    for name in names:
        by_family.setdefault("resolve" if family(name) == "weights" else family(name), []).append(name)
    return [[items[k] for items in by_family.values() if k < len(items)]
            for k in range(max(len(v) for v in by_family.values()))]


# Variants that edit different functions share a submission (a correct edit cannot hide another's mistake).
VARIANT_GROUPS = [
    ["jittered, strata in column order", "random by rng.uniform", "regular by linspace",
     "resolve: weights normalised first, then summed", "tent by clamp", "adaptive: pairs from the other end"],
    ["jittered by rng.uniform, pixel by pixel", "resolve: one pixel further than needed", "Gaussian with 9|d|²/(2r²)"],
]


def edits_of(table: dict, names: list[str]) -> dict[str, list[tuple[str, str]]]:
    out: dict[str, list[tuple[str, str]]] = {}
    for name in names:
        out.setdefault(table[name][0], []).extend(table[name][1])
    return out


def apply(file: str, edits: list[tuple[str, str]]) -> str:
    text = (SOLUTION_DIR / file).read_text()
    for old, new in edits:
        if text.count(old) != 1:
            raise AssertionError(f"{file}: the edit no longer applies ({text.count(old)} matches): {old!r}")
        text = text.replace(old, new)
    return text


def write(folder: Path, edits: dict[str, list[tuple[str, str]]]) -> Path:
    """A hook folder: the solution's files with these edits (file → edits)."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in FILES:
        (folder / name).write_text(apply(name, edits.get(name, [])))
    return folder
