"""Shared fixtures: ONE OpenGL context and one Renderer for the whole session (contexts are expensive-ish).

Tests that need GL are marked `@pytest.mark.gl`. Tests that count what a render builds take `fresh_renderer`:
a Renderer with its own resource cache and `built` counters, on the same shared context.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def gl_context():
    from framework.platforms import create_context

    ctx = create_context()
    yield ctx
    ctx.release()


@pytest.fixture(scope="session")
def renderer(gl_context):
    from framework.renderer import Renderer

    return Renderer(gl_context)


@pytest.fixture
def fresh_renderer(gl_context):
    from framework.renderer import Renderer

    return Renderer(gl_context)


@pytest.fixture(scope="session")
def prober(gl_context):
    """One Prober (hooks probed on the GL device) on the session's context, for every test folder."""
    from framework.probe import Prober

    return Prober(gl_context.gl)


@pytest.fixture
def write_scene(tmp_path):
    """write_scene(toml_text, name="scene.toml") → the path of the scene file, in tmp_path."""

    def write(text: str, name: str = "scene.toml") -> Path:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text))
        return path

    return write


@pytest.fixture
def cli_in_process(monkeypatch, gl_context):
    """Run `framework.cli.main` on the session's context (a second context in one process would steal
    the current one from the session's)."""
    import framework.cli

    monkeypatch.setattr(framework.cli, "_context", lambda args: gl_context)
    return framework.cli.main


GL_FIXTURES = {"gl_context", "renderer", "fresh_renderer", "cli_in_process"}


def pytest_collection_modifyitems(items):
    """A test that takes a GL fixture is a GL test even if its author forgot the marker."""
    for item in items:
        if GL_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.gl)
