"""Helpers for the sample library's tests: the profile a sample declares, a sample built into an
effect ready to render, and premultiplied float pictures."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shazzam.runtime.effect import Effect, Renderer

# Read with a pattern of its own, not the compiler's tag reader: the tests then check that the
# compiler's effective profile is the one the file declares.
_PROFILE = re.compile(r"^///\s*<profile>\s*(\S+?)\s*</profile>", re.MULTILINE)


def declared_profile(text: str) -> str:
    """The profile a sample's `/// <profile>ps_3_0</profile>` tag names; ps_2_0 when it names none."""
    match = _PROFILE.search(text)
    return match.group(1) if match else "ps_2_0"


def sample_effect(renderer: Renderer, path: Path) -> Effect:
    """The sample at `path` built as the editor would (ps_2_0 by default, its `<profile>` tag
    overriding that); fails the test when it does not build."""
    text = path.read_text(encoding="utf-8")
    build = build_effect(text, str(path), BuildOptions(profile="ps_2_0", languages=()))
    assert build.ok and build.glsl is not None, [d.format() for d in build.diagnostics]
    return renderer.effect(build.glsl, build.metadata)


def premultiplied(colour: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Straight RGB (h, w, 3) and alpha (h, w) as contiguous premultiplied float32 RGBA."""
    rgba = np.concatenate([colour * alpha[..., None], alpha[..., None]], axis=-1)
    return np.ascontiguousarray(rgba.astype(np.float32))
