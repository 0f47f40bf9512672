"""The blend-mode samples (samples/blend/) compute Photoshop's modes, as the W3C Compositing and
Blending spec defines them, composited source-over with premultiplied alpha.

Each effect is rendered on the GPU path (compiler -> GLSL -> runtime) with float textures and a
float target, and compared with an independent float64 numpy evaluation of the spec's formulas.
Straight colours are drawn from (k + 0.3) / 64, which never lands exactly on a mode's threshold
(0.25, 0.5, Cb + Cs = 1), so rounding cannot flip a piecewise formula.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from samples_helpers import premultiplied, sample_effect
from shazzam.runtime.effect import Renderer

BLEND = Path(__file__).resolve().parents[2] / "samples" / "blend"
SIZE = 48
OPACITY = 0.7


def lum(c: np.ndarray) -> np.ndarray:
    return c @ np.array([0.3, 0.59, 0.11])


def clip_color(c: np.ndarray) -> np.ndarray:
    y = lum(c)[..., None]
    n = c.min(axis=-1, keepdims=True)
    x = c.max(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.where(n < 0, y + (c - y) * y / (y - n), c)
        c = np.where(x > 1, y + (c - y) * (1 - y) / (x - y), c)
    return c


def set_lum(c: np.ndarray, luminosity: np.ndarray) -> np.ndarray:
    return clip_color(c + (luminosity - lum(c))[..., None])


def sat(c: np.ndarray) -> np.ndarray:
    return c.max(axis=-1) - c.min(axis=-1)


def set_sat(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    lo = c.min(axis=-1, keepdims=True)
    hi = c.max(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(hi > lo, (c - lo) * s[..., None] / (hi - lo), 0.0)


def soft_light(b: np.ndarray, s: np.ndarray) -> np.ndarray:
    d = np.where(b <= 0.25, ((16 * b - 12) * b + 4) * b, np.sqrt(b))
    return np.where(s <= 0.5, b - (1 - 2 * s) * b * (1 - b), b + (2 * s - 1) * (d - b))


def burn(b: np.ndarray, s: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return np.where(b == 1, 1.0, np.where(s == 0, 0.0, 1 - np.minimum(1, (1 - b) / s)))


def dodge(b: np.ndarray, s: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return np.where(b == 0, 0.0, np.where(s == 1, 1.0, np.minimum(1, b / (1 - s))))


def hard_light(b: np.ndarray, s: np.ndarray) -> np.ndarray:
    return np.where(s <= 0.5, 2 * b * s, 1 - 2 * (1 - b) * (1 - s))


def pick(cond: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.where(cond[..., None], a, b)


# B(Cb, Cs) of each mode, on straight colours (..., 3).
MODES = {
    "normal": lambda b, s: s,
    "darken": np.minimum,
    "multiply": lambda b, s: b * s,
    "color_burn": burn,
    "linear_burn": lambda b, s: np.maximum(b + s - 1, 0),
    "darker_color": lambda b, s: pick(lum(s) < lum(b), s, b),
    "lighten": np.maximum,
    "screen": lambda b, s: b + s - b * s,
    "color_dodge": dodge,
    "linear_dodge": lambda b, s: np.minimum(b + s, 1),
    "lighter_color": lambda b, s: pick(lum(s) > lum(b), s, b),
    "overlay": lambda b, s: hard_light(s, b),
    "soft_light": soft_light,
    "hard_light": hard_light,
    "vivid_light": lambda b, s: np.where(s <= 0.5, burn(b, 2 * s), dodge(b, 2 * s - 1)),
    "linear_light": lambda b, s: np.clip(b + 2 * s - 1, 0, 1),
    "pin_light": lambda b, s: np.where(s <= 0.5, np.minimum(b, 2 * s), np.maximum(b, 2 * s - 1)),
    "hard_mix": lambda b, s: (b + s >= 1).astype(float),
    "difference": lambda b, s: np.abs(b - s),
    "exclusion": lambda b, s: b + s - 2 * b * s,
    "subtract": lambda b, s: np.maximum(b - s, 0),
    "divide": lambda b, s: np.where(s == 0, 1.0, np.minimum(b / np.where(s == 0, 1, s), 1)),
    "hue": lambda b, s: set_lum(set_sat(s, sat(b)), lum(b)),
    "saturation": lambda b, s: set_lum(set_sat(b, sat(s)), lum(b)),
    "color": lambda b, s: set_lum(s, lum(b)),
    "luminosity": lambda b, s: set_lum(b, lum(s)),
}


def layer(seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(straight colour (h, w, 3), alpha (h, w)) on the threshold-free grid, some pixels clear."""
    rng = np.random.default_rng(seed)
    colour = (rng.integers(0, 64, (SIZE, SIZE, 3)) + 0.3) / 64
    alpha = rng.choice([0.0, 0.25, 0.6, 1.0, 1.0, 1.0], (SIZE, SIZE))
    return colour, alpha


def reference(mode: str, top: tuple[np.ndarray, np.ndarray], base: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Premultiplied RGBA: the mode's colour where both layers are, source-over elsewhere."""
    cs, a_s = top
    cb, a_b = base
    a_s = a_s * OPACITY
    mixed = np.clip(MODES[mode](cb, cs), 0, 1)
    a_s3, a_b3 = a_s[..., None], a_b[..., None]
    rgb = (1 - a_b3) * a_s3 * cs + (1 - a_s3) * a_b3 * cb + a_s3 * a_b3 * mixed
    return np.concatenate([rgb, (a_s + a_b * (1 - a_s))[..., None]], axis=-1)


def render(renderer: Renderer, name: str, inputs: list[np.ndarray], **values: float) -> np.ndarray:
    effect = sample_effect(renderer, BLEND / f"{name}.fx")
    for register, image in enumerate(inputs):
        effect.set_input(register, image, filter="nearest")
    for key, value in values.items():
        effect.set(key, value)
    return effect.render((SIZE, SIZE), float_output=True).astype(np.float64)


def test_every_photoshop_mode_has_a_sample():
    assert {p.stem for p in BLEND.glob("*.fx")} == set(MODES) | {"dissolve"}


@pytest.mark.parametrize("mode", sorted(MODES))
def test_blend_mode_matches_the_w3c_formula_with_premultiplied_source_over(renderer, mode):
    top, base = layer(1), layer(2)
    out = render(renderer, mode, [premultiplied(*top), premultiplied(*base)], Opacity=OPACITY)
    expected = reference(mode, top, base)
    worst = np.abs(out - expected).max()
    assert worst < 2e-3, f"{mode}: differs from the reference by up to {worst:.4f}"


def test_dissolve_shows_either_the_top_layer_over_the_base_or_the_base_alone(renderer):
    top, base = layer(3), layer(4)
    top_p, base_p = premultiplied(*top), premultiplied(*base)
    out = render(renderer, "dissolve", [top_p, base_p], Opacity=0.5, Grains=SIZE)
    over = top_p + (1 - top_p[..., 3:4]) * base_p
    is_over = np.abs(out - over).max(axis=-1) < 2e-3
    is_base = np.abs(out - base_p).max(axis=-1) < 2e-3
    assert np.all(is_over | is_base)
    differs = np.abs(over - base_p).max(axis=-1) > 0.01  # pixels where the choice is visible
    assert differs.sum() > 500
    share = np.mean(~is_base[differs])
    assert 0.3 < share < 0.7, f"top layer chosen in {share:.0%} of the grains, expected about half"


def test_opacity_zero_leaves_the_base_layer_untouched(renderer):
    top, base = layer(5), layer(6)
    base_p = premultiplied(*base)
    for mode in ("multiply", "hue", "vivid_light"):
        out = render(renderer, mode, [premultiplied(*top), base_p], Opacity=0.0)
        assert np.abs(out - base_p).max() < 1e-4, mode
