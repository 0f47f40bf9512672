"""Fixtures for the sample library's tests: a renderer on its own headless context per module."""

from __future__ import annotations

import pytest
from shazzam.runtime.context import create_context
from shazzam.runtime.effect import Renderer


@pytest.fixture(scope="module")
def renderer():
    r = Renderer(create_context())
    yield r
    r.release()
