"""Fixtures for the editor tests that render: one headless GL context per module, shared by every
preview and window of it, and a shown PreviewArea on it."""

from __future__ import annotations

import pytest
from shazzam.app.preview import PreviewArea
from shazzam.runtime.context import create_context


@pytest.fixture(scope="module")
def gl():
    return create_context()


@pytest.fixture
def area(qtbot, gl) -> PreviewArea:
    preview = PreviewArea(context=gl)
    qtbot.addWidget(preview)
    preview.resize(400, 300)
    preview.show()
    qtbot.waitExposed(preview)
    return preview
