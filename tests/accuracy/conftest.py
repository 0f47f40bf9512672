"""Fixtures for the accuracy tests: one GL context and renderer per test module (the reference
evaluator needs neither; the tests that compare back ends share them)."""

from __future__ import annotations

import pytest
from shazzam.runtime.context import create_context
from shazzam.runtime.effect import Renderer


@pytest.fixture(scope="module")
def gl_context():
    return create_context()


@pytest.fixture(scope="module")
def renderer(gl_context) -> Renderer:
    r = Renderer(gl_context)
    yield r
    r.release()
