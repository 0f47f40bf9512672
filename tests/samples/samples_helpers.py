"""Helpers for the sample library's tests: the profile a sample declares, a sample built into an
effect ready to render, and premultiplied float pictures."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shazzam.runtime.effect import Effect, Renderer

_PROFILE = re.compile(r"^\s*//\s*Profile:\s*(\S+)")


def declared_profile(text: str) -> str:
    """The profile a sample's first line names (`// Profile: ps_3_0`); ps_2_0 when it names none."""
    first = text.splitlines()[0] if text else ""
    match = _PROFILE.match(first)
    return match.group(1) if match else "ps_2_0"


def sample_effect(renderer: Renderer, path: Path) -> Effect:
    """The sample at `path` compiled for its declared profile; fails the test when it does not build."""
    text = path.read_text(encoding="utf-8")
    build = build_effect(text, str(path), BuildOptions(profile=declared_profile(text), languages=()))
    assert build.ok and build.glsl is not None, [d.format() for d in build.diagnostics]
    return renderer.effect(build.glsl, build.metadata)


def premultiplied(colour: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Straight RGB (h, w, 3) and alpha (h, w) as contiguous premultiplied float32 RGBA."""
    rgba = np.concatenate([colour * alpha[..., None], alpha[..., None]], axis=-1)
    return np.ascontiguousarray(rgba.astype(np.float32))
