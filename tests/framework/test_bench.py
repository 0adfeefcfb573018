"""`texgl bench` runs and prints its table (behaviour only: tests never assert timings)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from framework.cli import main

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.gl
def test_bench_prints_a_table_and_json():
    argv = [sys.executable, "-m", "framework.cli", "bench", "--runs", "7", "--contexts", "1", "--size", "64x64",
            "scenes/obj_tetrahedron.toml"]
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "| bare quad |" in done.stdout and "| obj_tetrahedron |" in done.stdout
    done = subprocess.run([sys.executable, "benchmarks/bench_scenes.py", "--json", *argv[4:]], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["scenes"]["bare quad"]["ratio"] == 1.0 and result["size"] == [64, 64]
    assert result["scenes"]["obj_tetrahedron"]["built"]["program"] == 1


def test_bench_refuses_too_few_runs(capsys):
    assert main(["bench", "--runs", "3"]) == 2
    assert "--runs" in capsys.readouterr().err
