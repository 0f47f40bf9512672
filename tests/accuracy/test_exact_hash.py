"""The library's integer hash (docs/accuracy.md: (77 x^2 + x) mod 1021 on whole numbers) is exact
in float32: the GPU, a float32 and a float64 evaluation give the same whole number in 0..1020 for
cell coordinates up to a million, negative ones included (only the final scaling to [0, 1) is
rounded). That is what lets hashing samples agree."""

from __future__ import annotations

import numpy as np
import pytest
from accuracy_helpers import build, gpu, pixel_shader, reference

HASH = """float2 Offset : register(c0);
float mod1021(float x) { return x - floor((x + 0.5) * (1.0 / 1021.0)) * 1021.0; }
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
float hash(float2 cell) { return scramble(mod1021(scramble(mod1021(cell.x)) + cell.y)) * (1.0 / 1021.0); }
"""


@pytest.mark.parametrize(
    "offset", [(0, 0), (-1500, 700), (250_000, -999_936), (999_000, 998_977), (1021 * 979 - 20, 1021 * 5 - 30)]
)
def test_the_integer_hash_is_the_same_whole_number_in_float32_float64_and_on_the_gpu(renderer, offset):
    # 64x64 pixels, cell = pixel + offset: 4096 different cells per offset.
    b = build(pixel_shader("float2 cell = floor(uv * 64.0) + Offset;\nreturn float4(hash(cell), cell / 1e6, 1);", HASH))
    values = {"Offset": offset}
    runs = [reference(b, (64, 64), values=values), reference(b, (64, 64), values=values, dtype=np.float32),
            gpu(renderer, b, (64, 64), values=values)]  # fmt: skip
    whole = [run[..., 0] * 1021 for run in runs]
    for w in whole:
        assert np.abs(w - np.round(w)).max() < 1e-3
    h = np.round(whole[0])
    assert all((np.round(w) == h).all() for w in whole[1:])
    assert h.min() >= 0 and h.max() <= 1020
    assert len(np.unique(h)) > 400  # spread over most of its ~511 values
