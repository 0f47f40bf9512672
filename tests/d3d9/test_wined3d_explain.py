"""tools/wined3d/explain.py: a pixel where two renders differ counts as *at a discontinuity* only
where the float64 reference itself jumps beyond 1/255 under a float32-sized nudge of uv or of an
input; elsewhere it is a real mismatch. No Wine needed: the renders here are made up around the
reference's own output."""

from __future__ import annotations

import numpy as np
from explain import differing_pixels, discontinuities, explain, split
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shazzam.runtime.oracle import quantize, render_reference

# floor(uv.x * 8 + 0.25) / 8 at width 16: uv.x * 8 + 0.25 = (x + 1) / 2 is whole at every odd x.
FLOOR = "float4 main(float2 uv : TEXCOORD) : COLOR { return float4(floor(uv.x * 8 + 0.25) / 8, uv.y, 0, 1); }"
# A threshold on an input's unpremultiplied red: 60 / 120 lands on it exactly, 61 / 120 does not.
THRESHOLD = """sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR { float4 c = tex2D(input, uv); return step(0.5, c.r / c.a); }"""
SIZE = (16, 4)


def compiled(source: str):
    b = build_effect(source, "Effect.fx", BuildOptions(profile="ps_2_0", languages=()))
    assert b.ok, [d.format() for d in b.diagnostics]
    return b.compilation.module, b.metadata


def threshold_input() -> np.ndarray:
    image = np.zeros((SIZE[1], SIZE[0], 4), np.uint8)
    image[..., 3] = 120
    image[..., 0] = 61
    image[:, 5, 0] = 60  # column 5: exactly on the edge
    return image


def test_split_counts_differing_pixels_inside_and_outside_the_discontinuous_mask():
    differing = np.zeros((3, 4), bool)
    differing[0, 1] = differing[2, 3] = differing[1, 0] = True
    discontinuous = np.zeros((3, 4), bool)
    discontinuous[0, 1] = discontinuous[1, 2] = True
    s = split(differing, discontinuous)
    assert (s.differing, s.at_discontinuities) == (3, 1)
    assert sorted(s.real) == [(0, 1), (3, 2)]
    assert not s.only_discontinuities


def test_a_difference_of_one_byte_is_not_a_differing_pixel():
    a = np.full((2, 2, 4), 100, np.uint8)
    b = a.copy()
    b[0, 0, 1] = 101
    b[1, 1, 2] = 102
    assert differing_pixels(a, b).tolist() == [[False, False], [False, True]]


def test_floor_edges_on_pixel_centres_are_discontinuities_and_the_columns_between_are_not():
    module, metadata = compiled(FLOOR)
    mask = discontinuities(module, metadata, SIZE, {})
    assert mask.all(axis=0).tolist() == [x % 2 == 1 for x in range(SIZE[0])]
    assert not mask[:, ::2].any()


def test_a_render_that_differs_on_a_floor_edge_is_explained_and_one_off_it_is_a_real_mismatch():
    module, metadata = compiled(FLOOR)
    want = quantize(render_reference(module, metadata, SIZE))
    on_edge = want.copy()
    on_edge[2, 3, 0] += 32  # x = 3: on floor's step
    assert explain(on_edge, want, module, metadata, {}).only_discontinuities
    off_edge = on_edge.copy()
    off_edge[1, 4, 0] += 32  # x = 4: between two steps
    s = explain(off_edge, want, module, metadata, {})
    assert (s.differing, s.at_discontinuities, s.real) == (2, 1, ((4, 1),))
    assert (s.got_right, s.want_right) == (0, 1)  # the made-up render is the one off the reference


def test_an_input_that_lands_exactly_on_a_threshold_is_a_discontinuity_and_its_neighbours_are_not():
    module, metadata = compiled(THRESHOLD)
    inputs = {0: threshold_input()}
    mask = discontinuities(module, metadata, SIZE, inputs)
    assert mask[:, 5].all()
    assert not np.delete(mask, 5, axis=1).any()


def test_renders_that_agree_have_nothing_to_explain():
    module, metadata = compiled(FLOOR)
    want = quantize(render_reference(module, metadata, SIZE))
    s = explain(want, want, module, metadata, {})
    assert (s.differing, s.at_discontinuities, s.real, s.only_discontinuities) == (0, 0, (), False)
