"""Texture filtering, compared like with like: a float texture is filtered exactly by both back
ends; an RGBA8 texture is filtered by llvmpipe in 8-bit fixed point (weights in 1/256, each
lerp rounded to a byte), which the reference reproduces when asked (`unorm8_filtering`)."""

from __future__ import annotations

import numpy as np
from accuracy_helpers import build, gpu, pixel_shader, reference

SHADER = pixel_shader("return tex2D(input, 0.25 + uv * 0.5);", "sampler2D input : register(s0);")


def _texels() -> np.ndarray:
    return np.random.default_rng(7).integers(0, 256, (2, 2, 4)).astype(np.uint8)


def test_a_float_texture_is_filtered_exactly_by_both_back_ends(renderer):
    image = _texels().astype(np.float32) / 255
    b = build(SHADER)
    out = gpu(renderer, b, (48, 48), inputs={0: image})
    assert np.abs(out - reference(b, (48, 48), inputs={0: image})).max() < 1e-6


def test_an_8bit_texture_is_filtered_in_fixed_point_on_llvmpipe_as_the_reference_emulates(renderer):
    image = _texels()
    b = build(SHADER)
    out = gpu(renderer, b, (48, 48), inputs={0: image})
    exact = reference(b, (48, 48), inputs={0: image})
    emulated = reference(b, (48, 48), inputs={0: image}, unorm8_filtering=True)
    assert np.abs(out - emulated).max() < 1e-6
    assert np.allclose(out * 255, np.round(out * 255), atol=1e-3)  # bytes, not blends
    assert np.abs(out - exact).max() > 0.5 / 255  # the exact filter is a different answer


def test_the_fixed_point_lerp_rounds_weights_to_256ths_and_results_to_bytes():
    # Two texels 0 and 255 along x, read at 1/4, 3/8 and 7/8 of the way: weight 64, 96, 224.
    b = build(pixel_shader("return tex2D(input, float2(0.25 + Where, 0.5));", "sampler2D input : register(s0);\nfloat Where : register(c0);"))
    image = np.zeros((1, 2, 4), np.uint8)
    image[0, 1] = [255, 3, 0, 255]
    image[0, :, 3] = 255
    for where, expected in ((0.125, [64, 1, 0]), (0.1875, [96, 1, 0]), (0.4375, [223, 3, 0])):
        out = reference(b, (1, 1), inputs={0: image}, values={"Where": where}, unorm8_filtering=True)[0, 0]
        assert (out[:3] * 255).round().tolist() == expected
