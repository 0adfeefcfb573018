"""The bench block: in docs/bench.md (the instructors' measurements; the top README links to it, the handouts,
which are the students', carry no bench tables), between `<!-- bench:begin sources=DIGEST -->` and
`<!-- bench:end -->`. DIGEST is of the files the figures come from (the bench's code, the render code, the
solutions' hooks, the bench scenes and their textures), so a test can say the block is stale without timing
anything: the timings themselves differ on every run and are never compared."""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

from autograder.assignments import discover

ROOT = Path(__file__).resolve().parents[2]
CHART = ROOT / "docs" / "bench" / "pareto.png"
JSON = ROOT / "docs" / "bench" / "bench.json"
SOURCES = ("framework/bench", "framework/renderer.py", "framework/plan", "framework/features", "framework/passes", "framework/hooks.py", "framework/gpu",
           "framework/shaders", "framework/textures", "framework/geometry", "framework/scene", "solutions",
           "scenes/03_prefiltering/plane_trilinear.toml", "scenes/03_prefiltering/zone_plate_trilinear.toml",
           "scenes/teapot.toml", "scenes/textures/chelsea.png", "scenes/07_solid/plane_turbulence.toml",
           "scenes/07_solid/marble_teapot.toml", "scenes/06_antialiasing",
           *(f"{a.relative}/bench.py" for a in discover()))  # the assignments' sections (framework/bench/sections.py)
CODE = {".py", ".glsl", ".toml", ".png"}
# no figure comes from these: where the block goes (this file) and the window's shader (texgl view's)
NOT_SOURCES = {"framework/bench/readmes.py", "framework/shaders/glsl/present.glsl"}
BLOCK = re.compile(r"<!-- bench:begin sources=(?P<digest>[0-9a-f]*) -->\n.*?<!-- bench:end -->", re.S)
HEADING = "## Run time against error (`texgl bench`)"
INTRO = (
    "Every filtering method (GL's and the solutions' hooks) on three scenes against a ground truth computed without "
    "the methods it ranks where it can be (exact in float64 for the checker plane, supersampled in float64 on the "
    "CPU for the zone plate, through GL_LINEAR for the teapot), its estimated error printed beside, its ★ said "
    "unresolved where it cannot separate them: RMS, max and FLIP error, ms per frame (medians, all methods interleaved in one process), texels fetched "
    "per pixel; then what each feature costs. `.venv/bin/texgl bench --out out/bench` (about 7 min on a quiet 2-core "
    "machine, 4 of them the antialiasing truths, cached after; `--quick` about 30 s) writes bench.json, bench.md and pareto.png; `texgl bench --update-readmes` rewrites this "
    "block and docs/bench/, and a test fails when their sources have changed since. The milliseconds are this "
    "machine's; the ratios are what compares across machines.")


def readmes() -> list[Path]:
    """Where the block goes: docs/bench.md, the instructors' (the handouts are the students': no bench tables)."""
    return [ROOT / "docs" / "bench.md"]


def _files(entry: str) -> list[Path]:
    path = ROOT / entry
    if path.is_file():
        return [path]
    return sorted(p for p in path.rglob("*") if p.is_file() and p.suffix in CODE and "__pycache__" not in p.parts
                  and not p.parent.name == "images"  # a README's own images are not a source of its figures
                  and p.relative_to(ROOT).as_posix() not in NOT_SOURCES)


def digest() -> str:
    h = hashlib.sha256()
    for entry in SOURCES:
        for path in _files(entry):
            h.update(path.relative_to(ROOT).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def recorded(text: str) -> str | None:
    """The digest a README's block was written from, or None when it has no block."""
    match = BLOCK.search(text)
    return match["digest"] if match else None


def block(path: Path, tables: str, sources: str) -> str:
    chart = CHART.relative_to(path.parent)
    return (f"<!-- bench:begin sources={sources} -->\n{HEADING}\n\n{INTRO}\n\n"
            f"![error against time, Pareto front marked]({chart.as_posix()})\n\n{tables}\n<!-- bench:end -->")


def with_block(text: str, new: str) -> str:
    """`text` with its block replaced by `new`, or `new` appended when it has none."""
    return BLOCK.sub(lambda _: new, text) if BLOCK.search(text) else text.rstrip("\n") + "\n\n" + new + "\n"


def update(tables: str) -> list[Path]:
    """Replace (or append) the block in every file of readmes(); the paths written."""
    sources = digest()
    for path in readmes():
        old = path.read_text() if path.is_file() else "# Measurements: `texgl bench`\n"
        path.write_text(with_block(old, block(path, tables, sources)))
    return readmes()
