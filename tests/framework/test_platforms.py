"""`texgl info` through each backend, and a clear error for an unknown backend."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from framework.cli import main

ROOT = Path(__file__).resolve().parents[2]


def _texgl(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "framework.cli", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=120, env=env)


@pytest.mark.gl
@pytest.mark.parametrize("backend", ["egl", "osmesa"])
def test_info(backend):
    done = _texgl("--backend", backend, "info")
    assert done.returncode == 0, done.stderr  # osmesa missing fails here: the project installs libosmesa6
    fields = dict(line.split(None, 1) for line in done.stdout.strip().splitlines())
    assert set(fields) >= {"backend", "gl_version", "renderer", "max_texture_size", "max_anisotropy",
                           "compute_shaders"}
    assert fields["backend"] == backend
    assert int(fields["max_texture_size"]) >= 8192 and float(fields["max_anisotropy"]) >= 1
    assert fields["compute_shaders"] == "True"  # GL 4.5 core is required
    assert fields["gl_version"].split()[0] >= "4.5"


@pytest.mark.gl
def test_info_json_and_the_environment_variable():
    done = _texgl("info", "--json", env={**os.environ, "TEXGL_BACKEND": "osmesa"})
    assert done.returncode == 0, done.stderr
    info = json.loads(done.stdout)
    assert info["backend"] == "osmesa" and isinstance(info["max_texture_size"], int)


def test_unknown_backend_in_the_environment(monkeypatch, capsys):
    monkeypatch.setenv("TEXGL_BACKEND", "vulkan")
    assert main(["info"]) == 2
    err = capsys.readouterr().err
    assert "TEXGL_BACKEND" in err and 'unknown backend "vulkan"' in err and "auto, egl, osmesa" in err
    assert "Traceback" not in err


def test_unknown_backend_in_a_subprocess():
    done = _texgl("info", env={**os.environ, "TEXGL_BACKEND": "directx"})
    assert done.returncode == 2 and "TEXGL_BACKEND" in done.stderr and "Traceback" not in done.stderr


def test_unknown_backend_option_is_refused_by_argparse(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--backend", "vulkan", "info"])
    assert info.value.code == 2 and "invalid choice" in capsys.readouterr().err
