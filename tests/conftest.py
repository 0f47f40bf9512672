"""Test-wide settings: every test runs headless (Qt offscreen, EGL without a display)."""

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
