"""The plagiarism signal: each hook file compared across the class after normalising away comments,
whitespace and names (every identifier that is not a GLSL/Python keyword or a builtin becomes `ID`), so
renaming variables and reformatting do not hide a copy. Two files' similarity is the Jaccard index of their
sets of SHINGLE-token runs (as MOSS's fingerprints, without the winnowing a class of 200 does not need): set
operations, so all pairs of a class take well under a second where an edit distance would take minutes. Pairs over the threshold are listed in the class
report for a person to look at; they never change a score. Files equal to the handout's stub are skipped:
every student who did nothing would pair with every other."""

from __future__ import annotations

import keyword
import re
from dataclasses import dataclass
from itertools import combinations
from pathlib import Path

from autograder.submission import EXPECTED, read_submission

THRESHOLD = 0.8
SHINGLE = 5
MIN_TOKENS = 30  # shorter files are alike by necessity
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/|#[^\n]*", re.S)
_TOKEN = re.compile(r"[A-Za-z_]\w*|\d+\.?\d*(?:[eE][-+]?\d+)?|\S")
_KEEP = set(keyword.kwlist) | {
    "float", "int", "uint", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec4", "mat2", "mat3",
    "mat4", "sampler2D", "in", "out", "inout", "uniform", "const", "return", "if", "else", "for", "while",
    "floor", "fract", "mod", "clamp", "mix", "abs", "min", "max", "sqrt", "atan", "acos", "asin", "sin", "cos",
    "pow", "log2", "exp2", "texture", "texelFetch", "textureSize", "textureLod", "dot", "length", "normalize",
    "np", "sum", "range", "len", "cumsum", "zeros", "reshape"}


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


def tokens(text: str) -> list[str]:
    text = _COMMENT.sub(" ", re.sub(r'"""[\s\S]*?"""', " ", text))
    return [t if (t in _KEEP or not (t[0].isalpha() or t[0] == "_")) else "ID" for t in _TOKEN.findall(text)]


def shingles(toks: list[str]) -> frozenset[tuple[str, ...]]:
    return frozenset(tuple(toks[k:k + SHINGLE]) for k in range(len(toks) - SHINGLE + 1))


def similar_pairs(folders: dict[str, Path], files: list[str], stubs: dict[str, str],
                  threshold: float = THRESHOLD) -> list[Pair]:
    assignment = EXPECTED.get(files[0]) if files else None  # the files as graded: the same layout rules
    submissions = {name: read_submission(folder, assignment) for name, folder in folders.items()}
    pairs = []
    for file in files:
        stub = tokens(stubs.get(file, ""))
        seqs: dict[str, frozenset] = {}
        for name, text in ((n, s.files.get(file)) for n, s in submissions.items()):
            if text is not None:
                t = tokens(text)
                if len(t) >= MIN_TOKENS and t != stub:
                    seqs[name] = shingles(t)
        for a, b in combinations(sorted(seqs), 2):
            x, y = seqs[a], seqs[b]
            if min(len(x), len(y)) >= threshold * max(len(x), len(y)):  # else the index cannot reach it
                ratio = len(x & y) / len(x | y)
                if ratio >= threshold:
                    pairs.append(Pair(file, a, b, round(ratio, 3)))
    return sorted(pairs, key=lambda p: (-p.similarity, p.file, p.a, p.b))
