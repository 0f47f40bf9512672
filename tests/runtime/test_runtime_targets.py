"""Render targets: RGBA8 quantises and clamps, RGBA16F keeps half precision, RGBA32F everything."""

import numpy as np
import pytest
from runtime_helpers import fragment
from shazzam.compiler.back.glsl import GlslShader
from shazzam.compiler.metadata import EffectMetadata

META = EffectMetadata("T", "N", "", "wpf", "ps_2_0", "main", "t.fx")
# 333.7 is beyond RGBA8's range and not a half float: each target shows what it stores.
SHADER = GlslShader(
    fragment("shz_color = vec4(0.25, 333.7, -0.5, 1.0);"),
    constant_count=0,
    int_count=0,
    bool_count=0,
    samplers={},
    mipmapped_samplers=frozenset(),
    uses_vpos=False,
    uses_derivatives=False,
)


# Half floats are 0.25 apart between 256 and 512; drivers may round (333.75) or truncate (333.5,
# as Mesa llvmpipe does) when they store one, so one step is the tolerance there.
@pytest.mark.parametrize(
    ("target", "dtype", "expected", "step"),
    [
        ("rgba8", np.uint8, [64, 255, 0, 255], 0),
        ("rgba16f", np.float16, [0.25, 333.7, -0.5, 1.0], 0.25),
        ("rgba32f", np.float32, [0.25, np.float32(333.7), -0.5, 1.0], 0),
    ],
)
def test_each_render_target_stores_its_own_precision(renderer, target, dtype, expected, step):
    out = renderer.effect(SHADER, META).render((3, 2), target=target)
    assert out.dtype == dtype
    assert out.shape == (2, 3, 4)
    np.testing.assert_allclose(out[1, 2].astype(np.float64), expected, rtol=0, atol=step)


def test_unknown_render_target_is_a_clear_error(renderer):
    with pytest.raises(ValueError, match="render target must be one of rgba8, rgba16f, rgba32f"):
        renderer.effect(SHADER, META).render((2, 2), target="rgb10")
