"""The real window under a real X server (Xvfb): it starts, renders the built-in sample and can
be captured. Prints the start-to-first-frame time; asserts only that a frame came."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from shazzam.runtime.images import load_image

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.skipif(shutil.which("Xvfb") is None, reason="Xvfb is not installed")
def test_the_window_renders_its_sample_under_xvfb(tmp_path: Path) -> None:
    out = tmp_path / "editor.png"
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "QT_QPA_PLATFORM")}
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "screenshots.py"), "--out", str(out),
                           "--timeout", "60"], capture_output=True, text=True, timeout=120, env=env, check=False)
    print(done.stdout.strip())
    assert done.returncode == 0, done.stdout + done.stderr
    assert "first frame after" in done.stdout
    image = load_image(out)
    assert image.shape[0] > 400 and image.shape[1] > 600
