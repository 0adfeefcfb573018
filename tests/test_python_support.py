"""The code base runs on every Python that pyproject.toml's requires-python admits (3.10: Gradescope's Ubuntu
22.04 image): vermin reads the source for features newer than that (modules, functions, syntax)."""

from __future__ import annotations

import re
import subprocess
import sys

from framework.hooks import ROOT

VERMIN = "import sys; from vermin.main import main; sys.exit(main())"  # vermin has no __main__ module


def _minimum_python() -> str:
    text = (ROOT / "pyproject.toml").read_text()
    return re.search(r'^requires-python = ">=(\d+\.\d+)"', text, re.M).group(1)


def test_requires_python_is_what_gradescope_offers():
    assert _minimum_python() == "3.10"


def test_no_feature_newer_than_requires_python():
    folders = [str(ROOT / f) for f in ("framework", "autograder", "tests", "benchmarks", "solutions")]
    run = subprocess.run([sys.executable, "-c", VERMIN, f"-t={_minimum_python()}-", "--no-tips", "--violations",
                          *folders], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
