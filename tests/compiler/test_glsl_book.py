"""Every complete shader printed in the book goes through the GLSL back end and renders what the
numpy reference back end computes (same registers, same float textures, within 1/255)."""

import numpy as np
import pytest
from bookshaders import book_shaders
from glsl_harness import render
from shazzam.compiler.back.glsl import emit_glsl
from shazzam.compiler.back.reference import Registers, evaluate
from shazzam.compiler.back.reference_sampling import SampledImage
from shazzam.compiler.driver import compile_hlsl

SIZE = (32, 32)

# Shaders whose output is chaotic in float32, so two correct implementations disagree at random
# pixels: not comparable pixel by pixel.
CHAOTIC = {"ch8_example_8_27": "frac(tan(fmod(212121212, 1000 * seed * pi))): a hash of a 9-digit constant"}


def compiled():
    for shader in book_shaders():
        comp = compile_hlsl(shader.source, f"{shader.name}.fx", profile="ps_3_0")
        if comp.ok and shader.name not in CHAOTIC:
            yield pytest.param(comp, id=shader.name)


@pytest.mark.parametrize("comp", list(compiled()))
def test_book_shader_renders_as_the_reference_evaluates_it(comp):
    shader = emit_glsl(comp.module)
    regs = np.array([[0.4 + 0.05 * (k % 5), 0.5, 0.3, 0.9] for k in range(224)])
    y, x = np.mgrid[0:16, 0:16] / 16.0
    image = np.stack([x, y, 0.5 + 0.25 * np.sin(6 * x * y), np.ones_like(x)], -1) * 0.9
    samplers = {u: SampledImage(image, "linear", "clamp", mipmaps=u in shader.mipmapped_samplers)
                for u in shader.samplers}  # fmt: skip
    expected = evaluate(comp.module, SIZE, Registers(c=regs), samplers, dtype=np.float32).color
    got = render(shader, SIZE, constants=regs, textures=dict.fromkeys(shader.samplers, image), nearest=False)
    assert np.isfinite(got).all()
    np.testing.assert_allclose(got, expected, atol=1 / 255, rtol=0)
