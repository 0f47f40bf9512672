"""The GLSL back end against the numpy reference back end: two independent readings of the IR.

Every shader of the differential corpus (traps included: there both back ends must give fxc's
answer) renders on llvmpipe and evaluates in numpy (float32) with the same registers and float
textures; they must agree within 1/255 on every pixel.
"""

from pathlib import Path

import numpy as np
import pytest
from glsl_harness import render
from shazzam.compiler.back.glsl import emit_glsl
from shazzam.compiler.back.reference import Registers, evaluate
from shazzam.compiler.back.reference_sampling import SampledImage
from shazzam.compiler.driver import compile_file

CORPUS = Path(__file__).resolve().parent / "diff_corpus"
SIZE = (32, 32)


def inputs() -> tuple[np.ndarray, np.ndarray, list[int], dict[int, np.ndarray]]:
    regs = np.array([[0.3 + 0.1 * (k % 7), 0.6 - 0.05 * (k % 9), 0.25, 0.8] for k in range(224)])
    ints = np.tile([[3, 0, 1, 0]], (16, 1))
    y, x = np.mgrid[0:16, 0:16] / 16.0
    textures = {}
    for unit in range(8):
        alpha = 0.6 + 0.4 * np.cos(x * 3 + unit)
        rgb = 0.5 + 0.5 * np.sin(np.stack([x * 7 + unit, y * 5 - unit, (x + y) * 4], -1))
        textures[unit] = np.concatenate([rgb * alpha[..., None], alpha[..., None]], -1)
    return regs, ints, [1] * 16, textures


@pytest.mark.parametrize("path", sorted(CORPUS.glob("*.fx")), ids=lambda p: p.stem)
def test_glsl_render_matches_the_reference_evaluation(path):
    text = path.read_text(encoding="utf-8")
    comp = compile_file(path, profile="ps_3_0" if "ps_3_0" in text.splitlines()[0] else "ps_2_0")
    assert comp.ok, [d.format() for d in comp.diagnostics]
    shader = emit_glsl(comp.module)
    regs, ints, bools, textures = inputs()
    samplers = {u: SampledImage(textures[u], "linear", "clamp", mipmaps=u in shader.mipmapped_samplers)
                for u in shader.samplers}  # fmt: skip
    registers = Registers(c=regs, i=ints, b=np.asarray(bools, bool))
    expected = evaluate(comp.module, SIZE, registers, samplers, dtype=np.float32).color
    got = render(shader, SIZE, constants=regs, ints=ints, bools=bools, textures=textures, nearest=False)
    np.testing.assert_allclose(got, expected, atol=1 / 255, rtol=0)
