"""The plagiarism signal on the class of issue 19 (no grading: similarity runs alone on the files): 35 copies
of the solution, 13 submissions derived from it by small edits, a ring of 6 near-copies of one buggy file
with renamed variables, 4 independent ones and 5 stubs. The ring must be listed whole (its 15 pairs), the
honest copies of the solution never paired (they are counted apart), and nothing else listed."""

from __future__ import annotations

import re
from itertools import combinations
from pathlib import Path

import pytest

from autograder.batch import similarity
from framework.hooks import ASSIGNMENTS, SOLUTIONS

HERE = Path(__file__).resolve().parent / "similarity_class"
FILE = "mapping.glsl"
SOLUTION = (SOLUTIONS / "01_mapping" / FILE).read_text()
STUB = (ASSIGNMENTS / "01_mapping" / FILE).read_text()
# small edits of the solution, one or two per derived submission (each `old` is in the solution)
EDITS = [
    [("return (p.xy + 1.0) * 0.5;", "return vec2((p.x + 1.0) * 0.5, (p.y + 1.0) * 0.5);")],
    [("float a = acos(c) / (2.0 * PI);", "float a = acos(c) * 0.5 / PI;")],
    [("return clamp(ivec2(mod(floor(uv * s * size), size)), ivec2(0), n - 1);",
      "return ivec2(mod(floor(uv * s * size), size));")],
    [("float theta = atan(length(q.xy), q.z);", "float theta = acos(q.z / length(q));")],
    [("return (p.xy + 1.0) * 0.5;", "return (p.xy + 1.0) / 2.0;")],
    [("return vec2(p.y >= 0.0 ? a : 1.0 - a, (p.z + 1.0) * 0.5);",
      "float u = p.y >= 0.0 ? a : 1.0 - a;\n    return vec2(u, (p.z + 1.0) / 2.0);")],
    [("vec2 size = vec2(n);", "vec2 size = vec2(float(n.x), float(n.y));")],
    [("return vec2(cylinder_uv(p).x, theta / PI);", "return vec2(cylinder_uv(p).x, theta * (1.0 / PI));")],
    [("float r = length(q);", "float r = sqrt(dot(q, q));")],
    [("(p.x == 0.0 && p.y == 0.0) ?", "(length(p.xy) == 0.0) ?")],
    [("float m = max(abs(p.x), abs(p.y));", "float m = max(abs(p.y), abs(p.x));"),
     ("return (p.xy + 1.0) * 0.5;", "return 0.5 * p.xy + 0.5;")],
    [("float a = acos(c) / (2.0 * PI);", "float a = acos(c) / PI / 2.0;"),
     ("return vec2(u < 0.0 ? u + 1.0 : u, (p.z + 1.0) * 0.5);", "return vec2(fract(u + 1.0), (p.z + 1.0) * 0.5);")],
    [("return (p.xy + 1.0) * 0.5;", "return (p.xy + 1.0) / 2.0;"),  # derived_04's edit too: by chance, no pair
     ("return clamp(ivec2(mod(floor(uv * s * size), size)), ivec2(0), n - 1);",
      "ivec2 k = ivec2(mod(floor(uv * s * size), size));\n    return clamp(k, ivec2(0), n - ivec2(1));")],
]
# the ring: the same buggy file, each copy with its own names and a small change of its own
RING_NAMES = [{}, {"radius": "r", "angle": "a"}, {"radius": "len", "angle": "theta", "u": "s_u", "v": "s_v"},
              {"radius": "rad", "angle": "phi", "i": "col", "j": "row"}, {"radius": "dist", "angle": "ang"},
              {"radius": "l", "angle": "w", "u": "x", "v": "y"}]
RING_CHANGES = [("", ""), ("// ", "// copied? no, mine: "), ("    ", "\t"),
                ("(p.z + 1.0) / 2.0);\n}\n\nvec2 cylinder_uv_atan", "0.5 * (p.z + 1.0));\n}\n\nvec2 cylinder_uv_atan"),
                ("angle = angle + 1.0;", "angle += 1.0;"), ("return ivec2(i, j);", "ivec2 t = ivec2(i, j);\n    return t;")]
COPIES, STUBS = 35, 5


def _edited(text: str, edits: list[tuple[str, str]]) -> str:
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


def _renamed(text: str, names: dict[str, str]) -> str:
    return re.sub(r"\b[A-Za-z_]\w*\b", lambda m: names.get(m[0], m[0]), text)


def build_class(root: Path) -> dict[str, Path]:
    """The issue's class as folders (name → folder): copy_NN, derived_NN, ring_N, independent_N, stub_N."""
    texts = {f"copy_{k:02d}": SOLUTION if k % 3 else re.sub(r"//[^\n]*", "", SOLUTION) for k in range(COPIES)}
    texts |= {f"derived_{k:02d}": _edited(SOLUTION, e) for k, e in enumerate(EDITS)}
    ring = (HERE / "ring.glsl").read_text()
    for k, (names, (old, new)) in enumerate(zip(RING_NAMES, RING_CHANGES)):
        assert old in ring
        texts[f"ring_{k}"] = _renamed(ring.replace(old, new), names)
    texts |= {p.stem: p.read_text() for p in sorted(HERE.glob("independent_*.glsl"))}
    texts |= {f"stub_{k}": STUB for k in range(STUBS)}
    folders = {}
    for name, text in texts.items():
        (root / name).mkdir(parents=True)
        (root / name / FILE).write_text(text)
        folders[name] = root / name
    return folders


def measure(folders: dict[str, Path]) -> dict:
    """The signal on the class, with its pair precision and recall against the ring's 15 pairs."""
    signal = similarity.compare(folders, [FILE], {FILE: {"solution": SOLUTION, "stub": STUB}})
    listed = {(p.a, p.b) for p in signal.pairs}
    truth = set(combinations(sorted(n for n in folders if n.startswith("ring_")), 2))
    return {"signal": signal, "listed": listed, "truth": truth, "true": len(listed & truth),
            "precision": len(listed & truth) / max(len(listed), 1), "recall": len(listed & truth) / len(truth),
            "lowest_ring": min((p.similarity for p in signal.pairs if (p.a, p.b) in truth), default=0.0)}


@pytest.fixture(scope="module")
def measured(tmp_path_factory) -> dict:
    return measure(build_class(tmp_path_factory.mktemp("similarity_class")))


def test_the_ring_is_listed_whole_and_alone(measured):
    assert len(measured["truth"]) == 15 and measured["listed"] >= measured["truth"]  # recall 1
    assert measured["listed"] == measured["truth"], measured["listed"] - measured["truth"]  # precision 1
    [group] = similarity.groups(measured["signal"].pairs)
    assert group.students == [f"ring_{k}" for k in range(6)] and group.lowest >= similarity.THRESHOLD


def test_honest_copies_of_the_solution_are_counted_apart_never_paired(measured):
    copies = measured["signal"].base_copies[FILE]
    assert copies == {"solution": [f"copy_{k:02d}" for k in range(COPIES)], "stub": [f"stub_{k}" for k in range(STUBS)]}
    assert not any(a.startswith(("copy_", "derived_")) or b.startswith(("copy_", "derived_"))
                   for a, b in measured["listed"])


def test_a_run_most_of_the_class_shares_is_no_evidence(tmp_path):
    """Twelve files sharing one long passage that is in no base file, each with a few lines of its own: the
    passage weighs nothing, so no pair; the same passage in two files only is listed."""
    common = "".join(f"float f{k}(vec3 p) {{ return p.x * {k}.0 + p.y / {k + 1}.0 - p.z; }}\n" for k in range(8))
    folders = {}
    for k in range(12):
        own = "".join(f"float g{k}_{j}(float x) {{ return x {'+-*/'[j % 4]} {k * 7 + j}.5; }}\n" for j in range(k % 3 + 1))
        (tmp_path / f"s{k}").mkdir()
        (tmp_path / f"s{k}" / FILE).write_text(common + own)
        folders[f"s{k}"] = tmp_path / f"s{k}"
    assert similarity.compare(folders, [FILE], {}).pairs == []
    pair = similarity.compare({n: folders[n] for n in ("s0", "s1")} | {
        f"x{k}": _other(tmp_path, k) for k in range(6)}, [FILE], {}).pairs
    assert [(p.a, p.b) for p in pair] == [("s0", "s1")]


def _other(root: Path, k: int) -> Path:
    folder = root / f"x{k}"
    folder.mkdir()
    (folder / FILE).write_text("".join(f"vec2 h{k}_{j}(vec2 q) {{ return q.yx * {j + k}.25 + vec2({k}.0, {j}.0); }}\n"
                                       for j in range(6)))
    return folder
