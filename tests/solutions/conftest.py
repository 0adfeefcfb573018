"""Fixtures for the solution tests: one Prober on the session's one GL context (tests/conftest.py)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def prober(gl_context):
    from framework.probe import Prober

    return Prober(gl_context.gl)
