"""Precision modes of the GLSL back end: fp16 and fp24 round every float value, fp32 is untouched.

The GLSL rounding helper is checked bit for bit against numpy (float16 for fp16, `quantize` for
fp24) on the GPU; whole shaders against numpy evaluations of the same rounded arithmetic.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from glsl_harness import VERTEX, gl_context, render, run_hlsl
from shazzam.compiler.back.glsl import emit_glsl
from shazzam.compiler.back.glsl_helpers import rounding
from shazzam.compiler.back.precision import FP16, FP24, FP32, quantize
from shazzam.compiler.driver import compile_hlsl

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).parent
REDUCED = ("fp16", "fp24")


def module(hlsl: str, profile: str = "ps_3_0"):
    comp = compile_hlsl(hlsl, "Test.fx", profile=profile)
    errors = [d.format() for d in comp.diagnostics if d.is_error]
    assert comp.module is not None and not errors, "\n".join(errors)
    return comp.module


def shader(body: str, prelude: str = "") -> str:
    return f"{prelude}\nfloat4 main(float2 uv : TEXCOORD, float2 pos : VPOS) : COLOR {{\n{body}\n}}\n"


# --------------------------------------------------------------------------- numpy reference
def test_numpy_fp16_quantize_is_numpys_float16_on_every_kind_of_float32():
    bits = np.random.default_rng(3).integers(0, 2**32, 200_000, dtype=np.uint64).astype(np.uint32)
    x = np.concatenate([bits.view(np.float32), special_values()])
    with np.errstate(over="ignore", invalid="ignore"):
        expect = x.astype(np.float16).astype(np.float64)
    assert same_floats(quantize(x, FP16), expect)


def test_numpy_fp32_quantize_is_the_identity_on_float32_values():
    x = np.random.default_rng(4).integers(0, 2**32, 100_000, dtype=np.uint64).astype(np.uint32).view(np.float32)
    with np.errstate(invalid="ignore"):  # signalling NaNs
        assert same_floats(quantize(x, FP32), x.astype(np.float64))


def test_numpy_fp24_keeps_16_mantissa_bits_flushes_below_2_to_the_minus_62_and_overflows_above_2_to_the_64():
    q = lambda v: float(quantize(v, FP24))  # noqa: E731
    assert q(1 + 2**-16) == 1 + 2**-16 and q(1 + 2**-18) == 1.0
    assert q(1 + 2**-17) == 1.0 and q(1 + 3 * 2**-17) == 1 + 2**-15  # ties to even
    assert q(2.0**-62) == 2.0**-62 and q(2.0**-63) == 0.0 and np.signbit(q(-(2.0**-70)))
    assert q(FP24.max_finite) == FP24.max_finite == (2 - 2**-16) * 2.0**63
    assert q(FP24.max_finite * (1 + 2**-18)) == FP24.max_finite and q(2.0**64) == np.inf
    assert q((2 - 2**-17) * 2.0**63) == np.inf  # the tie above the largest value goes to even: 2^64


# --------------------------------------------------------------------------- the GLSL helper
def special_values() -> np.ndarray:
    """Zeros, float32 and target denormals, normals' edges, ties, inf and NaN, with both signs."""
    f16 = [2.0**-24, 2.0**-25, 1.5 * 2.0**-24, 2.5 * 2.0**-24, 2.0**-14, 2.0**-14 * (1 - 2**-12), 65504.0,
           65519.99, 65520.0, 1 + 2**-11, 1 + 3 * 2**-11, 2047.0, 2049.0, 2051.0]  # fmt: skip
    f24 = [2.0**-62, 2.0**-62 * (1 - 2**-17), 2.0**-62 * (1 - 2**-18), 2.0**-63, FP24.max_finite,
           (2 - 2**-17) * 2.0**63, 1 + 2**-17, 1 + 3 * 2**-17, 1 + 2**-16, 1 + 2**-18]  # fmt: skip
    f32 = [0.0, 1e-45, 2.0**-126 * (1 - 2**-23), 2.0**-126, np.finfo(np.float32).max, 1.0, 0.1, np.inf, np.nan]
    values = np.array(f16 + f24 + f32, np.float64).astype(np.float32)
    ties = tie_patterns()
    return np.concatenate([values, -values, ties, -ties])


def tie_patterns() -> np.ndarray:
    """For every float32 exponent: mantissas exactly halfway between fp16 / fp24 neighbours, and
    one unit of float32 either side, so that rounding direction and ties to even both show."""
    exponent = np.arange(0, 255, dtype=np.uint32) << 23
    low = np.array([0x1000, 0x0FFF, 0x1001, 0x3000, 0x40, 0x3F, 0x41, 0xC0, 0x7FFFFF, 0x7FE000, 0x7FF000], np.uint32)
    high = np.array([0, 0x2000, 0x12340000, 0x00400000], np.uint32) & 0x7FFFFF
    bits = (exponent[:, None, None] | (high[None, :, None] | low[None, None, :]) & 0x7FFFFF).ravel()
    return bits.view(np.float32)


def same_floats(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal bit for bit (zeros by sign too), any NaN equal to any NaN."""
    with np.errstate(invalid="ignore"):  # signalling NaNs
        a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    nan = np.isnan(a) & np.isnan(b)
    return bool(np.all(nan | ((a == b) & (np.signbit(a) == np.signbit(b)))))


HELPER_TEST = """#version 330 core
in vec2 shz_uv;
out vec4 shz_color;
uniform sampler2D shz_s0;
{helper}
uint bits(vec2 halves) {{ return (uint(halves.x) << 16) | uint(halves.y); }}
vec2 halves(float x) {{ uint b = floatBitsToUint(x); return vec2(float(b >> 16), float(b & 0xffffu)); }}
void main() {{
    vec4 t = texelFetch(shz_s0, ivec2(gl_FragCoord.xy), 0);
    vec2 x = vec2(uintBitsToFloat(bits(t.xy)), uintBitsToFloat(bits(t.zw)));
    vec2 r = shz_round(x);
    shz_color = vec4(halves(r.x), halves(r.y));
}}
"""


def gpu_round(values: np.ndarray, fmt) -> np.ndarray:
    """values (float32) through the GLSL helper, bit-exactly: bits travel as 16-bit halves."""
    width = 256
    n = -(-len(values) // (2 * width)) * 2 * width
    bits = np.zeros(n, np.uint32)
    bits[: len(values)] = values.astype(np.float32).view(np.uint32)
    halves = np.stack([bits >> 16, bits & 0xFFFF], axis=-1).astype(np.float32).reshape(-1, width, 4)
    source = HELPER_TEST.format(helper="\n".join([rounding("float", fmt), rounding("vec2", fmt)]))
    out = render(source, (width, halves.shape[0]), textures={0: halves}).reshape(-1, 2)
    got = (out[:, 0].astype(np.uint32) << 16) | out[:, 1].astype(np.uint32)
    return got[: len(values)].view(np.float32)


def sweep() -> np.ndarray:
    rng = np.random.default_rng(11)
    random_bits = rng.integers(0, 2**32, 60_000, dtype=np.uint64).astype(np.uint32).view(np.float32)
    ramp = np.linspace(-70000, 70000, 20_001, dtype=np.float32)
    return np.concatenate([special_values(), random_bits, ramp, np.ldexp(np.float32(1), np.arange(-149, 128)).astype(np.float32)])


def test_glsl_fp16_rounding_is_numpys_float16_bit_for_bit():
    x = sweep()
    with np.errstate(over="ignore", invalid="ignore"):
        expect = x.astype(np.float16).astype(np.float32)
    got = gpu_round(x, FP16)
    assert same_floats(got, expect), first_difference(x, got, expect)


def test_glsl_fp24_rounding_matches_the_numpy_fp24_rounding_bit_for_bit():
    x = sweep()
    expect = quantize(x, FP24).astype(np.float32)
    got = gpu_round(x, FP24)
    assert same_floats(got, expect), first_difference(x, got, expect)


def first_difference(x, got, expect) -> str:
    for xi, g, e in zip(x, got, expect, strict=True):
        if not same_floats(g, e):
            return f"x = {xi!r} (0x{np.float32(xi).view(np.uint32):08x}): GLSL {g!r}, numpy {e!r}"
    return ""


# --------------------------------------------------------------------------- whole shaders
ONE_PLUS = shader("float one = pos.x * 0 + 1; return float4(one + 1 / Step - one, 0, 0, 1);", "float Step : register(c0);")


@pytest.mark.parametrize(
    ("precision", "step", "expected"),
    [("fp32", 2048, 2.0**-11), ("fp16", 2048, 0.0), ("fp24", 2048, 2.0**-11),
     ("fp24", 2**16, 2.0**-16), ("fp24", 2**18, 0.0), ("fp32", 2**18, 2.0**-18)],
)  # fmt: skip
def test_one_plus_a_small_step_keeps_or_loses_the_step_as_the_format_does(precision, step, expected):
    img = run_hlsl(ONE_PLUS, precision=precision, constants=[[step] * 4])
    assert img[0, 0, 0] == expected


@pytest.mark.parametrize(("precision", "fmt"), [("fp16", FP16), ("fp24", FP24)])
def test_arithmetic_is_rounded_after_every_operation_as_numpy_does_in_float32_then_the_format(precision, fmt):
    body = "float x = pos.x * 0.1 + pos.y * 0.3; float y = x * x - 1.7 * x; return float4(x, y, y * 3.3 + 2048.7, 1);"
    img = run_hlsl(shader(body), precision=precision, size=(16, 16))

    def q(v):
        return quantize(np.asarray(v, np.float32), fmt).astype(np.float32)

    py, px = np.mgrid[0:16, 0:16].astype(np.float32)
    x = q(q(px * q(0.1)) + q(py * q(0.3)))
    y = q(q(x * x) - q(q(1.7) * x))
    z = q(q(y * q(3.3)) + q(2048.7))
    np.testing.assert_array_equal(img[..., 0], x)
    np.testing.assert_array_equal(img[..., 1], y)
    np.testing.assert_array_equal(img[..., 2], z)
    assert not np.array_equal(z, (y * np.float32(3.3) + np.float32(2048.7)))  # the rounding shows


def test_every_float_output_of_a_busy_shader_is_a_value_of_the_format():
    prelude = "sampler2D input : register(s0); float Amount : register(c0); float3x3 Warp : register(c1);"
    body = (
        "float4 c = tex2D(input, uv); float s, k; sincos(uv.x * 7, s, k);"
        "float3 w = mul(float3(uv, 1), Warp); float l = length(w) + distance(uv, w.xy);"
        "float3 n = normalize(w + 0.1); float p = pow(uv.y + 0.01, Amount) + sqrt(uv.x) + log10(uv.y + 1);"
        "float2x3 m = float2x3(uv.xyx * 0.3, uv.yxy * 0.7); float3x2 mt = transpose(m) * 1.3;"
        "float3 mv = mul(float2(1.1, 0.9), m) + mul(mt, uv).xyx;"
        "return float4(c.r * s + k, l * n.x + mv.y, p + smoothstep(0.1, 0.9, uv.x) + fmod(uv.y * 5, 0.7),"
        "              lerp(c.g, n.y, 0.3) + mv.z);"
    )
    texture = np.random.default_rng(2).random((16, 16, 4)).astype(np.float32)
    constants = [[1.7] * 4, [0.9, 0.1, 0.2, 0], [0.3, 1.1, 0.4, 0], [0.5, 0.6, 1.3, 0]]
    exact = run_hlsl(shader(body, prelude), precision="fp32", size=(16, 16), constants=constants, textures={0: texture})
    assert not same_floats(quantize(exact, FP16), exact)  # the fp32 answer is not already fp16
    for precision, fmt, tolerance in (("fp16", FP16, 2.0**-7), ("fp24", FP24, 2.0**-13)):
        img = run_hlsl(shader(body, prelude), precision=precision, size=(16, 16), constants=constants, textures={0: texture})
        assert same_floats(quantize(img, fmt), img), precision
        np.testing.assert_allclose(img, exact, rtol=tolerance, atol=tolerance)


def test_textures_and_constant_registers_are_read_in_the_format():
    texture = np.full((4, 4, 4), 1 + 2**-11, np.float32)
    body = "return float4(tex2D(input, uv).r - 1, Value - 1, 0, 1);"
    prelude = "sampler2D input : register(s0); float Value : register(c0);"
    for precision, expected in (("fp32", 2.0**-11), ("fp16", 0.0)):
        img = run_hlsl(shader(body, prelude), precision=precision, constants=[[1 + 2**-11] * 4], textures={0: texture})
        assert img[0, 0, 0] == expected and img[0, 0, 1] == expected, precision


def test_integer_arithmetic_is_not_rounded():
    body = "int n = int(pos.x) * 0 + 2001; int m = n * 3 + 2; return float4(m - 6004, float(m) - 6004, 0, 1);"
    img = run_hlsl(shader(body), precision="fp16")
    assert img[0, 0, 0] == 1.0  # 6005 as an int; as fp16 it is 6004
    assert img[0, 0, 1] == 0.0  # the conversion to float rounds


def test_post_increment_of_a_float_is_rounded():
    body = "float f = pos.x * 0 + 2048; float old = f++; return float4(f - old, 0, 0, 1);"
    assert run_hlsl(shader(body), precision="fp32")[0, 0, 0] == 1.0
    assert run_hlsl(shader(body), precision="fp16")[0, 0, 0] == 0.0  # 2049 rounds to 2048 (ties to even)


def test_a_float_loop_that_stalls_in_fp16_stops_at_the_loop_cap_instead_of_hanging():
    body = "int n = 0; for (float f = 2048; f < 2050; f += 1) n++; return float4(n / 4096.0, 0, 0, 1);"
    assert run_hlsl(shader(body), precision="fp32")[0, 0, 0] == 2 / 4096
    assert run_hlsl(shader(body), precision="fp16")[0, 0, 0] == 1.0


def test_literals_are_rounded_once_at_emit_time_not_at_run_time():
    m = module(shader("return float4(uv.x * 0.1, 0.1, 1e-30, 1);"))
    fp16 = emit_glsl(m, precision="fp16").source
    assert "0.0999755859375" in fp16 and "0.1" not in fp16.replace("0.0999755859375", "")
    assert "shz_round(0.0" not in fp16 and "vec4(shz_round((l_uv.x * 0.0999755859375)), 0.0999755859375, 0.0, 1.0)" in fp16
    assert "0.10000038146972656" in emit_glsl(m, precision="fp24").source


# --------------------------------------------------------------------------- fp32 is today's output
def test_fp32_emits_exactly_the_glsl_of_the_back_end_without_precision_modes():
    m = module((HERE / "precision_fp32.fx").read_text())
    expected = (HERE / "precision_fp32.glsl").read_text()  # emitted before precision modes existed
    assert emit_glsl(m).source == expected
    assert emit_glsl(m, precision="fp32").source == expected
    assert "shz_round" in emit_glsl(m, precision="fp16").source


def sample_files() -> list[Path]:
    return sorted((ROOT / "samples").rglob("*.fx"))


def sample_profile(text: str) -> str:
    first = text.splitlines()[0] if text else ""
    return "ps_3_0" if first.replace(" ", "").lower() == "//profile:ps_3_0" else "ps_2_0"


def test_every_sample_compiles_and_links_in_every_precision_mode():
    ctx = gl_context()
    failures = []
    samples = sample_files()
    assert len(samples) > 50
    for path in samples:
        text = path.read_text()
        comp = compile_hlsl(text, str(path), profile=sample_profile(text))
        if comp.module is None or comp.errors:
            failures.append(f"{path.name}: does not compile")
            continue
        sources = {p: emit_glsl(comp.module, precision=p).source for p in ("fp32", *REDUCED)}
        assert "shz_round" not in sources["fp32"], path.name
        for precision, source in sources.items():
            try:
                ctx.program(vertex_shader=VERTEX, fragment_shader=source).release()
            except Exception as exc:  # noqa: BLE001 (collect every failure, then report)
                failures.append(f"{path.name} {precision}: {str(exc).splitlines()[:3]}")
    assert not failures, "\n".join(failures)
