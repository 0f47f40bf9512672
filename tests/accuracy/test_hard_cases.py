"""Numerical hard cases, each rendered through both back ends (the float64 reference and the GLSL
back end on llvmpipe) and held to what HLSL as fxc compiles it specifies. Where fxc and Direct3D 9
are silent, the reference follows Direct3D 10+ hardware (what WPF runs on today); where llvmpipe
legitimately answers otherwise, each back end's answer is asserted. docs/accuracy.md has the table.

Operands come from constant registers (Zero = 0, NegTwo = -2, Big = 1e30, Tiny = 2e-38, just
above the smallest normal float32) so that no compiler can fold them away."""

from __future__ import annotations

import math

import numpy as np
import pytest
from accuracy_helpers import build, gpu, pixel_shader, reference
from shazzam.runtime.effect import Effect
from shazzam.runtime.health import NAN, health
from shazzam.runtime.oracle import quantize

HEADER = """float Zero : register(c0);
float NegTwo : register(c1);
float Big : register(c2);
float Tiny : register(c3);
float Seed : register(c4);
sampler2D input : register(s0);"""
VALUES = {"Zero": 0.0, "NegTwo": -2.0, "Big": 1e30, "Tiny": 2e-38, "Seed": 0.0}
PROLOGUE = "float z = Zero; float n = NegTwo; float nan = z / z; float inf = 1.0 / z;\n"


def both(renderer, expression: str, size: tuple[int, int] = (1, 1), **kwargs) -> tuple[np.ndarray, np.ndarray]:
    """(reference, llvmpipe) raw RGBA of `return expression;` at the first pixel."""
    b = build(pixel_shader(PROLOGUE + f"return {expression};", HEADER), "ps_3_0")
    values = {**VALUES, **kwargs.pop("values", {})}
    ref = reference(b, size, values=values, **kwargs)
    out = gpu(renderer, b, size, values=values, **kwargs)
    return ref[0, 0], out[0, 0]


def agree(renderer, expression: str, expected: list[float], rel: float = 1e-6) -> None:
    """Both back ends give `expected` (NaN matches NaN, infinities by sign)."""
    for name, got in zip(("reference", "llvmpipe"), both(renderer, expression), strict=True):
        assert got.tolist() == pytest.approx(expected, rel=rel, nan_ok=True), f"{name}: {got.tolist()}"


# --------------------------------------------------------------------------- division by zero
RIPPLE = """float2 Center : register(c0);
float Frequency : register(c1);
sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = uv - Center;
    float r = length(d);
    float2 dir = d / r;          // no guard: 0 / 0 at the centre
    float wave = sin(r * Frequency);
    float4 c = tex2D(input, uv + dir * wave * 0.01);
    float shade = 1.0 + 0.5 * wave * dir.x;   // light from the left
    return float4(c.rgb * shade, c.a);
}
"""


def _grey(w: int, h: int) -> np.ndarray:
    return np.full((h, w, 4), 0.5, np.float32)


def test_the_health_map_finds_the_nan_at_an_unguarded_ripples_centre(renderer):
    # 5x5: pixel (2, 2) has uv (0.5, 0.5), exactly the centre.
    b = build(RIPPLE)
    values = {"Center": (0.5, 0.5), "Frequency": 40.0}
    effect: Effect = renderer.effect(b.glsl, b.metadata)
    effect.set("Center", (0.5, 0.5))
    effect.set("Frequency", 40.0)
    effect.set_input(0, _grey(5, 5))
    report = health(effect, (5, 5))
    assert report.nan_count == 1 and report.inf_count == 0
    assert report.mask[2, 2] == NAN and np.count_nonzero(report.mask) == 1
    ref = reference(b, (5, 5), values=values, inputs={0: _grey(5, 5)})
    assert np.isnan(ref[2, 2, :3]).all() and np.isfinite(np.delete(ref.reshape(-1, 4), 12, axis=0)).all()
    # What an RGBA8 target stores for NaN: 0 on both.
    assert quantize(ref)[2, 2, :3].tolist() == [0, 0, 0]
    assert effect.render((5, 5))[2, 2, :3].tolist() == [0, 0, 0]


def test_a_guarded_ripple_is_healthy_at_its_centre(renderer):
    b = build(RIPPLE.replace("d / r;", "d / max(r, 0.0001);"))
    effect = renderer.effect(b.glsl, b.metadata)
    effect.set("Center", (0.5, 0.5))
    effect.set("Frequency", 40.0)
    effect.set_input(0, _grey(5, 5))
    assert health(effect, (5, 5)).nan_count == 0
    ref = reference(b, (5, 5), values={"Center": (0.5, 0.5), "Frequency": 40.0}, inputs={0: _grey(5, 5)})
    assert np.isfinite(ref).all()


def test_dividing_by_zero_gives_signed_infinity_and_zero_over_zero_nan(renderer):
    agree(renderer, "float4(1 / z, -1 / z, z / z, 1)", [math.inf, -math.inf, math.nan, 1])


def test_unpremultiplying_a_transparent_pixel_is_nan_and_stores_black(renderer):
    b = build(pixel_shader("float4 c = tex2D(input, uv);\nc.rgb /= c.a;\nreturn float4(c.rgb * 0.5, 1);", HEADER))
    clear = np.zeros((2, 2, 4), np.float32)
    ref = reference(b, (2, 2), inputs={0: clear})
    out = gpu(renderer, b, (2, 2), inputs={0: clear})
    assert np.isnan(ref[..., :3]).all() and np.isnan(out[..., :3]).all()
    assert (quantize(ref)[..., :3] == 0).all() and (quantize(out)[..., :3] == 0).all()


# --------------------------------------------------------------------------- fxc's maths
def test_fmod_and_float_modulo_truncate_toward_zero_with_negative_operands(renderer):
    agree(renderer, "float4(fmod(n - 5, 3), fmod(7, n - 1), (n - 5) % 3, (n - 5) % (n - 1))", [-1, 1, -1, -1])


def test_integer_modulo_keeps_the_dividends_sign(renderer):
    agree(renderer, "float4((int)(n - 5) % 3, 7 % (int)(n - 1), (int)(n - 5) / 2, 1)", [-1, 1, -3, 1])


def test_pow_of_a_negative_base_uses_its_magnitude(renderer):
    # fxc: pow(x, y) = exp2(y * log2(|x|)), so pow(-2, 3) = 8 and pow(-2, 0.5) = sqrt(2).
    agree(renderer, "float4(pow(n, 3), pow(n, 2), pow(n, 0.5), pow(z, 2))", [8, 4, math.sqrt(2), 0])


def test_pow_of_zero_to_zero_is_nan_in_the_reference_and_zero_on_llvmpipe(renderer):
    # exp2(0 * log2(0)) = exp2(0 * -inf) = exp2(NaN): NaN by IEEE rules; llvmpipe's exp2 gives 0.
    ref, out = both(renderer, "float4(pow(z, z), pow(z, -1), 0, 1)")
    assert math.isnan(ref[0]) and out[0] == 0
    assert ref[1] == out[1] == math.inf


def test_sqrt_rsqrt_and_log_of_zero_and_negatives_take_the_magnitude(renderer):
    agree(renderer, "float4(sqrt(z), sqrt(n - 2), rsqrt(z), rsqrt(n - 2))", [0, 2, math.inf, 0.5])
    agree(renderer, "float4(log(z), log(n * 0.5), log2(n - 6), log10(n * 50))", [-math.inf, 0, 3, 2], rel=1e-5)


def test_normalize_of_a_zero_vector_is_nan(renderer):
    # fxc: x * rsq(dot(x, x)) = 0 * inf.
    agree(renderer, "float4(normalize(float3(z, z, z)), 1)", [math.nan, math.nan, math.nan, 1])


def test_atan2_of_zero_zero_is_finite_on_both_and_zero_in_the_reference(renderer):
    ref, out = both(renderer, "float4(atan2(z, z), atan2(z, n), atan2(-z, n), atan2(n, z))")
    assert ref[0] == 0.0  # C99's atan2(+0, +0)
    assert out[0] == pytest.approx(3 * math.pi / 4, abs=1e-5)  # llvmpipe's polynomial at 0/0
    for got in (ref, out):
        assert got[1:].tolist() == pytest.approx([math.pi, -math.pi, -math.pi / 2], rel=1e-6)


# --------------------------------------------------------------------------- NaN through the clamps
def test_saturate_min_max_and_clamp_return_the_number_not_the_nan(renderer):
    # Direct3D 10+ (and the HLSL documentation's table): max(NaN, x) = x; saturate(NaN) = 0.
    agree(renderer, "float4(saturate(nan), min(nan, 0.25), max(0.5, nan), clamp(nan, 0.2, 0.8))", [0, 0.25, 0.5, 0.2])


def test_step_sign_and_comparisons_with_nan_are_false(renderer):
    agree(renderer, "float4(step(nan, 1), step(0, nan), sign(nan), nan < 1 || nan >= 1 ? 1 : 0)", [0, 0, 0, 0])


def test_lerp_extrapolates_outside_zero_to_one(renderer):
    agree(renderer, "float4(lerp(2, 4, n + 1), lerp(2, 4, -n), lerp(2, 4, nan), 1)", [0, 6, math.nan, 1])


def test_smoothstep_with_equal_edges_is_a_step(renderer):
    # HLSL defines smoothstep as t = saturate((x - a) / (b - a)), t * t * (3 - 2 * t): with a == b
    # that is a step (0/0 saturates to 0). GLSL leaves a >= b undefined, so the GLSL back end
    # must spell the formula out rather than call GLSL's smoothstep.
    agree(renderer, "float4(smoothstep(0.5, 0.5, 0.7 + z), smoothstep(0.5, 0.5, 0.3 + z), smoothstep(0.5, 0.5, 0.5 + z), 1)", [1, 0, 0, 1])


# --------------------------------------------------------------------------- range
def test_overflow_becomes_infinity_as_in_float32(renderer):
    # The reference computes in float64 but keeps float32's range: exp(89) > FLT_MAX.
    agree(renderer, "float4(exp(89 + z), Big * Big, -Big * Big, exp(89 + z) / exp(88 + z))", [math.inf, math.inf, -math.inf, math.inf])


def test_a_product_below_the_smallest_normal_float_flushes_to_zero(renderer):
    # 2e-38 * 1e-3 = 2e-41 is a float32 denormal: Direct3D 10+ flushes it, so does llvmpipe;
    # multiplying the flushed zero back up stays zero.
    agree(renderer, "float4(Tiny * (0.001 + z), -Tiny * (0.001 + z) * Big, Tiny * Big, 1)", [0, 0, 2e-8, 1], rel=1e-6)


def test_an_intermediate_denormal_is_flushed_by_the_reference_and_reassociated_away_by_llvmpipe(renderer):
    # (Tiny * 0.5) * 4: the reference flushes the denormal 1e-38 in the middle; LLVM folds the
    # two literals first (Tiny * 2), so on llvmpipe the denormal never exists.
    ref, out = both(renderer, "float4(Tiny * 0.5 * 4, 0, 0, 1)")
    assert ref[0] == 0.0
    assert out[0] == pytest.approx(4e-38, rel=1e-6)


def test_a_constant_folded_to_a_denormal_is_flushed_by_the_reference_only(renderer):
    # The product of two literals is folded by the compiler; GLSL keeps the denormal literal,
    # the reference (like D3D hardware reading it into arithmetic) flushes it.
    ref, out = both(renderer, "float4(1e-38 * 1e-3 * 1e30, 0, 0, 1)")
    assert ref[0] == 0.0
    assert out[0] == pytest.approx(1e-11, rel=1e-3)


# --------------------------------------------------------------------------- pseudo-random numbers
def test_a_sine_hash_of_huge_arguments_stays_finite_and_in_zero_to_one(renderer):
    # frac(tan(x)) and frac(sin(x) * 43758.5453) for x up to 1e30: the values themselves are
    # meaningless (every back end reduces the argument its own way); only the range is.
    expression = (
        "float4(frac(tan(uv.x * Big)), frac(sin(uv.y * Big) * 43758.5453),"
        " frac(sin(dot(uv, float2(12.9898, 78.233)) * Big) * 43758.5453), frac(tan(uv.x * 1e7 + uv.y)))"
    )
    b = build(pixel_shader(PROLOGUE + f"return {expression};", HEADER), "ps_3_0")
    for got in (reference(b, (16, 16), values=VALUES), gpu(renderer, b, (16, 16), values=VALUES)):
        assert np.isfinite(got).all()
        assert (got >= 0).all() and (got < 1).all()


def test_frac_of_a_tiny_negative_number_rounds_up_to_one(renderer):
    # frac(x) = x - floor(x): -1e-20 - (-1) is 1 in float arithmetic, on both back ends.
    agree(renderer, "float4(frac(-Tiny * 1e18), frac(n * 0.75), frac(Big), 1)", [1, 0.5, 0, 1])


# --------------------------------------------------------------------------- sampling odd coordinates
def test_sampling_at_infinite_coordinates_reads_the_clamped_edge(renderer):
    image = np.zeros((4, 4, 4), np.float32)
    image[..., 0] = np.arange(4)[None, :] / 4  # column
    image[..., 1] = np.arange(4)[:, None] / 4  # row
    image[..., 3] = 1
    ref, out = both(renderer, "tex2D(input, float2(inf, -inf))", inputs={0: image})
    assert ref.tolist() == out.tolist() == [0.75, 0, 0, 1]


def test_sampling_at_a_nan_coordinate_is_a_hole_in_the_reference_and_the_far_edge_on_llvmpipe(renderer):
    image = np.full((4, 4, 4), 0.5, np.float32)
    image[:, -1, 0] = 1.0
    ref, out = both(renderer, "tex2D(input, float2(nan, 0.5))", inputs={0: image})
    assert ref.tolist() == [0, 0, 0, 0]
    assert out.tolist() == [1.0, 0.5, 0.5, 0.5]


# --------------------------------------------------------------------------- integer division by zero
def test_integer_division_by_zero_gives_zero_and_the_remainder_the_dividend(renderer):
    # Undefined in D3D9 (its ints are floats); both back ends keep a == (a / b) * b + a % b.
    agree(renderer, "float4((int)(n - 5) / (int)z, (int)(n - 5) % (int)z, 7 / (int)z, 7 % (int)z)", [0, -7, 0, 7])


# --------------------------------------------------------------------------- llvmpipe's optimiser
def test_dividing_by_an_expression_llvmpipe_proves_zero_is_not_ieee_there(renderer):
    # b - b and b * 0 are 0 for every finite b: Mesa folds them, then folds the division by that
    # constant zero without IEEE's infinities. The reference keeps IEEE (±inf); on llvmpipe the
    # results are finite. A shader that divides by a uniform that happens to be 0 is unaffected
    # (test_dividing_by_zero_gives_signed_infinity_and_zero_over_zero_nan).
    ref, out = both(renderer, "float4((uv.x + 1) / (n - n), -(uv.x + 1) / (n - n), (uv.x + 1) / (n * 0), 1)")
    assert ref[:3].tolist() == [math.inf, -math.inf, -math.inf]  # n * 0 is -0 for n = -2
    assert np.isfinite(out[:3]).all()


# --------------------------------------------------------------------------- level of detail
def _llvmpipe_lod(rho: float) -> float:
    """llvmpipe's level of detail: half a piecewise-linear log2 of rho squared."""
    e = math.floor(math.log2(rho * rho))
    return 0.5 * (e + rho * rho / 2**e - 1)


@pytest.mark.parametrize(("dx", "dy"), [((0.2, 0.0), (0.0, 0.1)), ((0.1, 0.1), (0.0, 0.05))])
def test_explicit_gradients_pick_the_exact_level_in_the_reference_and_an_approximate_one_on_llvmpipe(
    renderer, dx: tuple[float, float], dy: tuple[float, float]
):
    # GL (and D3D) allow an approximate level of detail: llvmpipe's is up to 0.09 levels lower.
    y, x = np.mgrid[0:16, 0:16]
    image = np.stack([(x + y) % 2, x / 15, y / 15, np.ones_like(x)], -1).astype(np.float32)
    grad = build(pixel_shader(f"return tex2Dgrad(input, uv, float2{dx}, float2{dy});", HEADER), "ps_3_0")
    rho = 16 * max(math.hypot(*dx), math.hypot(*dy))

    def at_level(lod: float) -> np.ndarray:
        b = build(pixel_shader(f"return tex2Dlod(input, float4(uv, 0, {lod!r}));", HEADER), "ps_3_0")
        return reference(b, (16, 16), inputs={0: image})

    assert np.allclose(reference(grad, (16, 16), inputs={0: image}), at_level(math.log2(rho)))
    assert np.allclose(gpu(renderer, grad, (16, 16), inputs={0: image}), at_level(_llvmpipe_lod(rho)), atol=1e-5)


# --------------------------------------------------------------------------- discard
def test_a_discarded_pixel_is_transparent_black_whatever_was_rendered_before(renderer):
    # WPF renders an effect into a cleared intermediate, so a discarded pixel is (0, 0, 0, 0);
    # the reference says so. The GPU path must not show what an earlier render left behind.
    white = build(pixel_shader("return float4(1, 1, 1, 1);"))
    holes = build(pixel_shader("if (uv.x < 0.5) discard;\nreturn float4(0.5, 0.5, 0.5, 0.5);"))
    gpu(renderer, white, (4, 2))
    out = gpu(renderer, holes, (4, 2))
    ref = reference(holes, (4, 2))
    assert ref[:, :2].tolist() == [[[0, 0, 0, 0]] * 2] * 2
    assert out.tolist() == ref.tolist()


# --------------------------------------------------------------------------- derivatives at the edge
def test_derivatives_at_the_last_column_of_an_odd_size_agree(renderer):
    # The GPU shades helper pixels beyond the edge to complete the last 2x2 quads; so does the reference.
    b = build(pixel_shader("return float4(ddx(uv.x * uv.x), ddy(uv.y), 0, 1);"), "ps_3_0")
    ref, out = reference(b, (7, 5)), gpu(renderer, b, (7, 5))
    assert np.allclose(ref, out, atol=1e-6)
    assert ref[0, 6, 0] == pytest.approx((7.5**2 - 6.5**2) / 49)


def test_derivatives_are_coarse_in_the_reference_and_fine_on_llvmpipe(renderer):
    # D3D leaves the precision of ddx/ddy to the hardware ("the exact calculation is up to the
    # hardware vendor"): the reference takes one difference per 2x2 quad (its top row for ddx, its
    # left column for ddy), llvmpipe one per row and column. They differ where the gradient varies
    # inside a quad, here uv.x * uv.y on an 8x8 grid (values scaled by 64: one step per pixel).
    b = build(pixel_shader("return float4(ddx(uv.x * uv.y) * 64, ddy(uv.x * uv.y) * 64, 0, 1);"), "ps_3_0")
    ref, out = reference(b, (8, 8)), gpu(renderer, b, (8, 8))
    centre = np.arange(8) + 0.5
    quad = (np.arange(8) & ~1) + 0.5
    assert np.allclose(ref[..., 0], np.broadcast_to(quad[:, None], (8, 8)))  # ddx = v of the quad's top row
    assert np.allclose(out[..., 0], np.broadcast_to(centre[:, None], (8, 8)))  # ddx = v of the pixel's own row
    assert np.allclose(ref[..., 1], np.broadcast_to(quad[None, :], (8, 8)))
    assert np.allclose(out[..., 1], np.broadcast_to(centre[None, :], (8, 8)))
