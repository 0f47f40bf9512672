"""Differential tests on seeded random programs: the GLSL back end on llvmpipe and the float64
reference compute the same values (within 1e-3, relative or absolute) on every pixel where the
program is well conditioned, that is where a float32 evaluation of the reference agrees with the
float64 one to that tolerance (a floor or a comparison right at a float32 rounding step is not
a semantic difference). The generators are in random_programs.py."""

from __future__ import annotations

import numpy as np
import pytest
from accuracy_helpers import build, gpu, pixel_shader, reference
from random_programs import expression_shader, statement_shader

SIZE = (16, 16)
PROGRAMS = [("expression", seed) for seed in range(60)] + [("statements", seed) for seed in range(60)]


def close(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.isclose(x, y, rtol=1e-3, atol=1e-3) | (np.isnan(x) & np.isnan(y))


@pytest.fixture(scope="module")
def clear():
    return build(pixel_shader("return float4(0, 0, 0, 0);"))


@pytest.mark.parametrize(("kind", "seed"), PROGRAMS, ids=[f"{k}-{s}" for k, s in PROGRAMS])
def test_random_program_gives_the_same_values_through_both_back_ends(kind: str, seed: int, renderer, clear):
    source = expression_shader(seed) if kind == "expression" else statement_shader(seed)
    b = build(source, "ps_3_0")
    exact = reference(b, SIZE)
    rounded = reference(b, SIZE, dtype=np.float32)
    # The runtime does not clear its target before a render: clear it, so that discarded pixels
    # read transparent black as WPF's would.
    gpu(renderer, clear, SIZE)
    out = gpu(renderer, b, SIZE)
    conditioned = close(exact, rounded)
    assert conditioned.mean() > 0.5, "too few well-conditioned pixels to compare"
    bad = conditioned & ~close(out, exact)
    where = np.argwhere(bad)[:3].tolist()
    assert not bad.any(), f"{bad.sum()} values differ, first at (y, x, channel) {where}:\n{source}"
