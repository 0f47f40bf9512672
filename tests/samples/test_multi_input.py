"""The multi-input samples (samples/multi_input/) do what their descriptions say, checked on
inputs whose answer is known: a flat map changes nothing, a grey lookup table gives grey, a
white mask keeps everything and a black one nothing, and so on.

Rendered through the compiler, the GLSL back end and the runtime with float textures, nearest
sampling and a float target.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from samples_helpers import premultiplied, sample_effect
from shazzam.runtime.effect import Renderer

ROOT = Path(__file__).resolve().parents[2]
MULTI = ROOT / "samples" / "multi_input"
W, H = 64, 48


def constant(*rgba: float, size: tuple[int, int] = (W, H)) -> np.ndarray:
    """A premultiplied float image of one straight colour."""
    r, g, b, a = rgba
    return np.ascontiguousarray(np.broadcast_to(np.array([r * a, g * a, b * a, a], np.float32), (size[1], size[0], 4)))


def picture() -> np.ndarray:
    """Premultiplied float RGBA with detail in every column and a half-transparent band."""
    y, x = np.mgrid[0:H, 0:W] / np.array([H, W])[:, None, None]
    rgb = np.stack([0.5 + 0.45 * np.sin(x * 23), 0.5 + 0.45 * np.cos(y * 17 + x * 5), x * 0.8 + 0.1], axis=-1)
    alpha = np.where(y > 0.8, 0.5, 1.0)
    return premultiplied(rgb, alpha)


def render(renderer: Renderer, name: str, inputs: dict[str, np.ndarray], filter: str = "nearest", **values) -> np.ndarray:
    effect = sample_effect(renderer, MULTI / f"{name}.fx")
    assert {s.name for s in effect.metadata.samplers} == set(inputs), "the test must feed every input"
    for sampler_name, image in inputs.items():
        effect.set_input(sampler_name, image, filter=filter)
    for key, value in values.items():
        effect.set(key, value)
    return effect.render((W, H), float_output=True)


def luma(premultiplied: np.ndarray) -> np.ndarray:
    alpha = np.maximum(premultiplied[..., 3:4], 1e-4)
    return (premultiplied[..., :3] / alpha) @ np.array([0.2126, 0.7152, 0.0722])


def test_colour_lookup_through_a_grey_ramp_gives_the_luma_in_grey(renderer):
    ramp = np.linspace(0, 1, 256, dtype=np.float32)
    grey_map = np.ascontiguousarray(np.stack([ramp, ramp, ramp, np.ones(256, np.float32)], axis=-1)[None])
    image = picture()
    # Linear filtering between the table's entries is what makes a 256-entry table continuous.
    out = render(renderer, "color_lookup", {"input": image, "ColorMap": grey_map}, filter="linear", Strength=1.0)
    expected = luma(image)[..., None] * image[..., 3:4]
    assert np.abs(out[..., :3] - expected).max() < 2e-3
    assert np.allclose(out[..., 3], image[..., 3])


def test_colour_lookup_at_strength_zero_is_the_input(renderer):
    image = picture()
    out = render(renderer, "color_lookup", {"input": image, "ColorMap": constant(1, 0, 0, 1, size=(256, 1))}, Strength=0.0)
    assert np.abs(out - image).max() < 1e-4


def test_displacement_by_a_mid_grey_map_changes_nothing(renderer):
    image = picture()
    out = render(renderer, "displacement_map", {"input": image, "DisplacementMap": constant(0.5, 0.5, 0.5, 1)})
    assert np.abs(out - image).max() < 1e-5


def test_displacement_by_full_red_shifts_the_picture_left_by_scale(renderer):
    image = picture()
    out = render(renderer, "displacement_map", {"input": image, "DisplacementMap": constant(1, 0.5, 0.5, 1)}, Scale=4 / W)
    # Each pixel shows what lies 4 pixels to its right (the last 4 columns read the clamped edge).
    assert np.abs(out[:, : W - 4] - image[:, 4:]).max() < 1e-5


@pytest.mark.parametrize("mask_value, invert, keeps", [(1.0, 0.0, True), (0.0, 0.0, False), (0.0, 1.0, True), (1.0, 1.0, False)])
def test_mask_keeps_the_input_where_the_mask_says(renderer, mask_value, invert, keeps):
    image = picture()
    mask = constant(mask_value, mask_value, mask_value, 1)
    out = render(renderer, "mask", {"input": image, "Mask": mask}, Threshold=0.5, Feather=0.2, Invert=invert)
    assert np.abs(out - (image if keeps else 0)).max() < 1e-5


def test_channel_merge_takes_one_channel_from_each_input(renderer):
    out = render(renderer, "channel_merge", {"input": constant(0.2, 0.2, 0.2, 1), "GreenSource": constant(0.5, 0.5, 0.5, 1),
                                              "BlueSource": constant(0.8, 0.8, 0.8, 1)})
    assert np.allclose(out, [0.2, 0.5, 0.8, 1.0], atol=1e-4)


def test_channel_merge_uses_the_largest_alpha_and_stays_premultiplied(renderer):
    out = render(renderer, "channel_merge", {"input": constant(1, 1, 1, 0.25), "GreenSource": constant(1, 1, 1, 0.5),
                                              "BlueSource": constant(0, 0, 0, 0)})
    assert np.allclose(out, [0.5, 0.5, 0.0, 0.5], atol=1e-4)


def test_chroma_key_replaces_the_key_colour_and_keeps_the_rest(renderer):
    key = (31 / 255, 191 / 255, 58 / 255)
    foreground = np.array(constant(*key, 1))
    foreground[:, : W // 2] = [0.8, 0.2, 0.3, 1.0]  # left half: far from green
    background = constant(0.1, 0.2, 0.9, 1)
    out = render(renderer, "chroma_key", {"input": np.ascontiguousarray(foreground), "Background": background})
    assert np.abs(out[:, W // 2 :] - background[:, W // 2 :]).max() < 1e-4
    assert np.abs(out[:, : W // 2] - foreground[:, : W // 2]).max() < 1e-4


def test_sphere_leaves_the_input_alone_outside_the_globe(renderer):
    image = picture()
    out = render(renderer, "texture_map", {"input": image, "SurfaceTexture": constant(1, 0, 0, 1)}, Radius=0.2,
                 Center=(0.5, 0.5), AspectRatio=W / H)
    y, x = np.mgrid[0:H, 0:W]
    d = np.hypot(((x + 0.5) / W - 0.5) * W / H, (y + 0.5) / H - 0.5)  # in picture heights: round
    outside = d > 0.21
    assert np.abs(out[outside] - image[outside]).max() < 1e-5
    centre = out[H // 2, W // 2]
    assert centre[0] > 0.5 and centre[1] < 0.05 and centre[3] > 0.99  # the red texture, lit, opaque


@pytest.mark.parametrize("name, map_name", [("glass_refraction", "GlassTexture"), ("cloth_ripple", "NoiseMap")])
def test_a_flat_height_map_neither_bends_nor_shades(renderer, name, map_name):
    image = picture()
    out = render(renderer, name, {"input": image, map_name: constant(0.6, 0.6, 0.6, 1)})
    assert np.abs(out - image).max() < 1e-5


def test_dappled_light_in_full_shade_darkens_by_the_shade_amount(renderer):
    image = picture()
    out = render(renderer, "dappled_light", {"input": image, "LeafNoise": constant(0, 0, 0, 1)}, Shade=0.3)
    assert np.abs(out[..., :3] - image[..., :3] * 0.7).max() < 1e-5
    assert np.allclose(out[..., 3], image[..., 3])


def test_normal_map_lighting_facing_the_light_is_brighter_than_facing_away(renderer):
    image = constant(0.5, 0.5, 0.5, 1)
    normals = np.zeros((H, W, 4), np.float32)
    normals[..., 3] = 1
    # Left half tilted towards -x (the light is at the left), right half towards +x.
    normals[:, : W // 2, :3] = np.array([-0.6, 0, 0.8]) * 0.5 + 0.5
    normals[:, W // 2 :, :3] = np.array([0.6, 0, 0.8]) * 0.5 + 0.5
    out = render(renderer, "normal_map_lighting", {"input": image, "NormalMap": normals},
                 LightPosition=(0.0, 0.5, 0.3), Specular=0.0, Ambient=0.0)
    left, right = out[:, W // 4 - 2 : W // 4 + 2, 0].mean(), out[:, 3 * W // 4 - 2 : 3 * W // 4 + 2, 0].mean()
    assert left > right + 0.1
    assert np.all(out[..., :3] <= out[..., 3:4] + 1e-6)
