"""The plagiarism signal, as MOSS and JPlag give it: each hook file compared across the class after
normalising away comments, whitespace and names (every identifier that is not a GLSL/Python keyword or a
builtin becomes `ID`), so renaming variables and reformatting do not hide a copy. A file is its set of
SHINGLE-token runs (k-grams, as MOSS's fingerprints, without the winnowing a class of 200 does not need), and:

- the runs of the base files (the instructor's solution and the handout's stub) are left out first (MOSS's
  `-b`, JPlag's base code): a class's honest copies of the solution share only base code, so they share
  nothing here; the submissions equal to a base file are counted apart (`base_copies`), never paired;
- each remaining run weighs by its rarity in the class: 1 − (df − 1) / (COMMON · N) for a run in df of the N
  submissions of the file, so a run of one file weighs 1 and one that COMMON of the class holds nothing
  (MOSS's `-m` as a slope, not a cliff): code most of the class shares is no evidence of copying. (An IDF
  weight, log(N / df), would weigh each copy's own small edit about twice its shared code and break a ring
  of near-copies: measured, 2 of its 15 pairs below the threshold on the class of the tests.)
- two files' similarity is the weighted Jaccard index of their runs, and a pair is listed only when it is at
  THRESHOLD or more over at least MIN_SHARED shared runs (JPlag's minimum match: two tiny leftovers of the
  solution, equal by chance, are no evidence either).

Set operations: all pairs of a class take well under a second. Pairs are a signal for a person to look at,
never a score."""

from __future__ import annotations

import keyword
import re
from collections import Counter
from dataclasses import dataclass, field
from itertools import combinations
from pathlib import Path

from autograder.submission import EXPECTED, read_submission

THRESHOLD = 0.8
SHINGLE = 5
MIN_TOKENS = 30  # shorter files are alike by necessity
MIN_SHARED = 20  # shared weighted runs of 5 tokens: about 24 tokens outside the base files, three lines of code
COMMON = 0.5  # a run in more than this share of the class's files weighs nothing
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/|#[^\n]*", re.S)
_TOKEN = re.compile(r"[A-Za-z_]\w*|\d+\.?\d*(?:[eE][-+]?\d+)?|\S")
# names that stay themselves, per language: a GLSL variable named `len` is a name, a Python `len` a builtin
_GLSL_KEEP = {
    "float", "int", "uint", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec4", "mat2", "mat3",
    "mat4", "sampler2D", "in", "out", "inout", "uniform", "const", "return", "if", "else", "for", "while", "do",
    "break", "continue", "true", "false", "void", "struct", "discard",
    "floor", "fract", "mod", "clamp", "mix", "abs", "min", "max", "sqrt", "atan", "acos", "asin", "sin", "cos",
    "pow", "log2", "exp2", "texture", "texelFetch", "textureSize", "textureLod", "dot", "length", "normalize",
    "inversesqrt", "step", "smoothstep", "sign", "ceil", "round", "cross", "reflect"}
_PY_KEEP = set(keyword.kwlist) | {"np", "sum", "range", "len", "cumsum", "zeros", "reshape", "float", "int", "abs",
                                  "min", "max", "round"}


@dataclass(frozen=True)
class Pair:
    file: str
    a: str
    b: str
    similarity: float


@dataclass(frozen=True)
class Group:
    file: str
    students: list[str]
    lowest: float  # the lowest similarity among the pairs that link them


@dataclass(frozen=True)
class Signal:
    pairs: list[Pair]
    base_copies: dict[str, dict[str, list[str]]] = field(default_factory=dict)  # file → base → who handed it in


def groups(pairs: list[Pair]) -> list[Group]:
    """Students linked by pairs, per file (connected components): a class where twelve share one file is one
    row to look at, not sixty-six pairs. Largest first."""
    parent: dict[tuple[str, str], tuple[str, str]] = {}

    def root(x):
        while parent.setdefault(x, x) != x:
            x = parent[x]
        return x

    for p in pairs:
        parent[root((p.file, p.a))] = root((p.file, p.b))
    members: dict[tuple[str, str], list[str]] = {}
    for node in parent:
        members.setdefault(root(node), []).append(node[1])
    out = [Group(r[0], sorted(m), min(p.similarity for p in pairs if p.file == r[0] and root((p.file, p.a)) == r))
           for r, m in members.items()]
    return sorted(out, key=lambda g: (-len(g.students), g.file, g.students))


def tokens(text: str, python: bool = False) -> list[str]:
    text = _COMMENT.sub(" ", re.sub(r'"""[\s\S]*?"""', " ", text))
    keep = _PY_KEEP if python else _GLSL_KEEP
    return [t if (t in keep or not (t[0].isalpha() or t[0] == "_")) else "ID" for t in _TOKEN.findall(text)]


def shingles(toks: list[str]) -> frozenset[tuple[str, ...]]:
    return frozenset(tuple(toks[k:k + SHINGLE]) for k in range(len(toks) - SHINGLE + 1))


def compare(folders: dict[str, Path], files: list[str], bases: dict[str, dict[str, str]],
            threshold: float = THRESHOLD) -> Signal:
    """The class's similar pairs per hook file, the base files' runs left out (`bases`: file → {"solution":
    text, "stub": text}), and who handed in a base file itself (equal after normalising)."""
    assignment = EXPECTED.get(files[0]) if files else None  # the files as graded: the same layout rules
    submissions = {name: read_submission(folder, assignment) for name, folder in folders.items()}
    pairs, copies = [], {}
    for file in files:
        python = file.endswith(".py")
        base_tokens = {kind: tokens(text, python) for kind, text in bases.get(file, {}).items()}
        base = frozenset().union(*(shingles(t) for t in base_tokens.values()))
        own: dict[str, frozenset] = {}
        n = 0
        for name, sub in submissions.items():
            text = sub.files.get(file)
            if text is None:
                continue
            t = tokens(text, python)
            n += 1
            kind = next((k for k, b in base_tokens.items() if t == b), None)
            if kind is not None:
                copies.setdefault(file, {}).setdefault(kind, []).append(name)
            elif len(t) >= MIN_TOKENS:
                own[name] = shingles(t) - base
        df = Counter(g for runs in own.values() for g in runs)
        weight = {g: 1.0 - (k - 1) / (COMMON * n) for g, k in df.items() if k - 1 < COMMON * n}
        runs = {name: {g: weight[g] for g in grams if g in weight} for name, grams in own.items()}
        mass = {name: sum(w.values()) for name, w in runs.items()}
        for a, b in combinations(sorted(runs), 2):
            x, y = runs[a], runs[b]
            if not mass[a] or not mass[b] or min(mass[a], mass[b]) < threshold * max(mass[a], mass[b]):
                continue  # the weighted index cannot reach the threshold
            shared = x.keys() & y.keys()
            if len(shared) < MIN_SHARED:
                continue
            common = sum(x[g] for g in shared)
            ratio = common / (mass[a] + mass[b] - common)
            if ratio >= threshold:
                pairs.append(Pair(file, a, b, round(ratio, 3)))
    return Signal(sorted(pairs, key=lambda p: (-p.similarity, p.file, p.a, p.b)),
                  {f: {k: sorted(v) for k, v in sorted(c.items())} for f, c in sorted(copies.items())})
