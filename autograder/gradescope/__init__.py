"""`texgl gradescope ASSIGNMENT -o autograder.zip`: the zip Gradescope's "zip file upload" expects, with
`setup.sh`, `run_autograder` (and its `fallback_results.py`) at its root and the project beside them (no
solutions: the references were rendered from them already)."""

from __future__ import annotations

import zipfile
from pathlib import Path

from framework.hooks import ROOT

HERE = Path(__file__).resolve().parent
SCRIPTS = ("setup.sh", "run_autograder", "fallback_results.py")  # at the zip's root, executable
INCLUDE = ["pyproject.toml", "README.md", "framework", "autograder", "assignments", "scenes"]
SKIP_PARTS = {"__pycache__", ".pytest_cache", "gradescope"}


def build(assignment: str, output: Path, isolation: str = "uid-fallback") -> list[str]:
    """The zip; `isolation` (in its ISOLATION file) is the weakest level setup.sh and run_autograder accept."""
    names = []
    output.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as z:
        for script in SCRIPTS:
            info = zipfile.ZipInfo(script)
            info.external_attr = 0o755 << 16
            z.writestr(info, (HERE / script).read_bytes())
            names.append(script)
        z.writestr("ASSIGNMENT", assignment + "\n")
        z.writestr("ISOLATION", isolation + "\n")
        for top in INCLUDE:
            path = ROOT / top
            files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
            for f in files:
                rel = f.relative_to(ROOT)
                if SKIP_PARTS & set(rel.parts) or f.suffix == ".pyc":
                    continue
                z.write(f, str(rel))
                names.append(str(rel))
    return names
