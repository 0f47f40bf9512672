"""The transition samples (samples/transitions/) start on their input and end on Texture2.

Every transition is rendered through the compiler, the GLSL back end and the runtime with float
textures, nearest sampling and a float target: at Progress 0 it must give back the input
exactly (alpha included, so a half-transparent old picture must not let the new one through),
at Progress 1 the second picture, and in between something that is neither.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from samples_helpers import premultiplied, sample_effect
from shazzam.runtime.effect import Renderer
from shazzam.runtime.images import load_image, to_float

ROOT = Path(__file__).resolve().parents[2]
TRANSITIONS = sorted((ROOT / "samples" / "transitions").glob("*.fx"))
SIZE = (64, 48)


def picture(seed: int) -> np.ndarray:
    """Premultiplied float RGBA: smooth colour blobs, a hard edge, some half-transparent pixels."""
    rng = np.random.default_rng(seed)
    h, w = SIZE[1], SIZE[0]
    y, x = np.mgrid[0:h, 0:w] / np.array([h, w])[:, None, None]
    phases = rng.random((3, 2)) * 6
    rgb = np.stack([0.5 + 0.5 * np.sin(x * 7 + p[0]) * np.cos(y * 5 + p[1]) for p in phases], axis=-1)
    rgb[(x > 0.6) & (y < 0.3)] = rng.random(3)
    alpha = np.where((x < 0.2) & (y > 0.7), 0.4, 1.0)
    return premultiplied(rgb, alpha)


@pytest.fixture(scope="module")
def inputs() -> dict[int, np.ndarray]:
    clouds = to_float(load_image(ROOT / "textures" / "clouds.png"))
    return {0: picture(1), 1: picture(2), 2: np.ascontiguousarray(clouds)}


def render_at(renderer: Renderer, path: Path, inputs: dict[int, np.ndarray], progress: float) -> np.ndarray:
    effect = sample_effect(renderer, path)
    for sampler in effect.metadata.samplers:
        effect.set_input(sampler.register, inputs[sampler.register], filter="nearest")
    effect.set("Progress", progress)
    return effect.render(SIZE, float_output=True)


def test_there_are_at_least_twenty_transitions_all_with_progress_and_a_second_input():
    assert len(TRANSITIONS) >= 20
    for path in TRANSITIONS:
        text = path.read_text(encoding="utf-8")
        assert "float Progress : register(c0);" in text, path.name
        assert "sampler2D Texture2 : register(s1);" in text, path.name
        assert "<defaultValue>0.5</defaultValue>\nfloat Progress" in text, path.name


@pytest.mark.parametrize("path", TRANSITIONS, ids=lambda p: p.stem)
def test_transition_starts_on_the_input_and_ends_on_the_second_picture(renderer, inputs, path):
    start = render_at(renderer, path, inputs, 0.0)
    end = render_at(renderer, path, inputs, 1.0)
    assert np.abs(start - inputs[0]).max() < 2e-3, f"Progress 0 differs from the input by {np.abs(start - inputs[0]).max():.4f}"
    assert np.abs(end - inputs[1]).max() < 2e-3, f"Progress 1 differs from Texture2 by {np.abs(end - inputs[1]).max():.4f}"


@pytest.mark.parametrize("path", TRANSITIONS, ids=lambda p: p.stem)
def test_transition_midway_is_neither_picture(renderer, inputs, path):
    middle = render_at(renderer, path, inputs, 0.5)
    assert np.abs(middle - inputs[0]).max() > 0.05
    assert np.abs(middle - inputs[1]).max() > 0.05
    assert np.isfinite(middle).all()
