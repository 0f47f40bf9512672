"""The float64 reference evaluator on real HLSL: masked control flow, parameter passing, stores,
integer and float arithmetic, the intrinsics with outputs, `mul`, derivatives, sampling and the
pixel trace. Every expected value is worked out by hand from HLSL's rules."""

from __future__ import annotations

import numpy as np
import pytest
from accuracy_helpers import build, pixel_shader, reference, trace

W, H = 8, 4  # pixel x has uv.x = (x + 0.5) / 8
X = (np.arange(W) + 0.5) / W


def row(out: np.ndarray, channel: int = 0) -> np.ndarray:
    """One channel of the top row of a render."""
    return out[0, :, channel]


def run(body: str, header: str = "", profile: str = "ps_2_0", **kwargs) -> np.ndarray:
    return reference(build(pixel_shader(body, header), profile), (W, H), **kwargs)


# --------------------------------------------------------------------------- control flow
def test_a_return_in_one_branch_retires_only_those_pixels():
    out = run("float r = 0.25;\nif (uv.x < 0.5) { return float4(1, 0, 0, 1); }\nelse { r = 0.75; }\nreturn float4(r, 0, 0, 1);")
    assert row(out).tolist() == [1, 1, 1, 1, 0.75, 0.75, 0.75, 0.75]


def test_a_return_inside_a_helper_function_only_leaves_that_function():
    header = "float f(float x) { if (x < 0.5) return 0.1; return 0.9; }"
    out = run("float a = f(uv.x);\nreturn float4(a, a + 0.05, 0, 1);", header)
    assert np.allclose(row(out), np.where(X < 0.5, 0.1, 0.9))
    assert np.allclose(row(out, 1), np.where(X < 0.5, 0.15, 0.95))


def test_break_and_continue_act_per_pixel():
    # Pixel x counts the odd i below x (continue skips even i, break stops at i == x).
    body = (
        "int n = (int)(uv.x * 8.0); float s = 0;\n"
        "for (int i = 0; i < 8; i++) {\n if (i == n) break;\n if (i % 2 == 0) continue;\n s += 1;\n}\n"
        "return float4(s, 0, 0, 1);"
    )
    out = run(body, profile="ps_3_0")
    assert row(out).tolist() == [x // 2 for x in range(W)]


def test_do_while_runs_its_body_once_before_the_first_test():
    out = run("float k = 0;\ndo { k += 1; } while (k < uv.x * 8.0 - 2.0);\nreturn float4(k, 0, 0, 1);", profile="ps_3_0")
    # k grows until k >= x - 1.5: at least once, then ceil(x - 1.5).
    assert row(out).tolist() == [max(1, int(np.ceil(x - 1.5))) for x in range(W)]


def test_while_loops_end_per_pixel():
    out = run("float k = 0;\nwhile (k < uv.x * 8.0) { k += 2; }\nreturn float4(k, 0, 0, 1);", profile="ps_3_0")
    assert row(out).tolist() == [2 * np.ceil((x + 0.5) / 2) for x in range(W)]


def test_switch_falls_through_and_takes_the_default():
    body = (
        "int n = (int)(uv.x * 8.0); float r = 0;\n"
        "switch (n) {\n case 0: r += 1;\n case 1: r += 10; break;\n case 2: r = 5; break;\n"
        " default: r = 100;\n case 6: r += 1000;\n}\nreturn float4(r, 0, 0, 1);"
    )
    out = run(body, profile="ps_3_0")
    assert row(out).tolist() == [11, 10, 5, 1100, 1100, 1100, 1000, 1100]


def test_discard_and_clip_leave_transparent_black():
    out = run("if (uv.x > 0.75) discard;\nclip(uv.x - 0.25);\nreturn float4(1, 1, 1, 1);")
    assert row(out, 3).tolist() == [0, 0, 1, 1, 1, 1, 0, 0]


def test_discard_in_a_helper_retires_the_pixel_in_the_caller_too():
    header = "void kill(float x) { if (x < 0.5) discard; }"
    b = build(pixel_shader("float hits = 0;\nkill(uv.x);\nhits += 1;\nreturn float4(hits, 0, 0, 1);", header))
    assert row(reference(b, (W, H)), 3).tolist() == [0, 0, 0, 0, 1, 1, 1, 1]
    _, discarded = trace(b, (W, H), (1, 0))
    _, kept = trace(b, (W, H), (6, 0))
    assert [e.value for e in discarded] == [0.0]  # nothing runs after the discard
    assert [e.value for e in kept] == [0.0, 1.0]


def test_a_loop_with_a_discard_stops_running_for_that_pixel():
    # The discarded pixel must not keep the loop (and its count) going.
    body = (
        "float k = 0;\n[loop] for (int i = 0; i < 6; i++) { k += 1; if (uv.x < 0.5 && k >= 2) discard; }\n"
        "return float4(k / 8.0, 0, 0, 1);"
    )
    out = run(body, profile="ps_3_0")
    assert row(out).tolist() == [0, 0, 0, 0, 0.75, 0.75, 0.75, 0.75]


# --------------------------------------------------------------------------- parameters and storage
def test_out_and_inout_parameters_copy_in_and_out():
    header = "void f(in float a, out float b, inout float c) { b = a * 2; c = c + a; a = 100; }"
    out = run("float a = 1, b = 7, c = 3;\nf(a, b, c);\nreturn float4(a, b, c, 1);", header)
    assert out[0, 0].tolist() == [1, 2, 4, 1]


def test_an_out_parameter_is_written_only_on_the_pixels_that_made_the_call():
    header = "void set(out float b) { b = 5; }"
    out = run("float b = 1;\nif (uv.x < 0.5) set(b);\nreturn float4(b, 0, 0, 1);", header)
    assert row(out).tolist() == [5, 5, 5, 5, 1, 1, 1, 1]


def test_an_out_parameter_into_a_swizzle_and_an_array_element():
    header = "void two(out float2 v) { v = float2(3, 4); }"
    body = "float4 c = 0; float a[3] = { 0, 0, 0 };\ntwo(c.wy);\nfloat2 t; two(t); a[1] = t.y;\nreturn float4(c.x, c.y, c.w, a[1]);"
    out = run(body, header)
    assert out[0, 0].tolist() == [0, 4, 3, 4]


def test_static_locals_keep_their_value_across_calls_within_a_pixel():
    header = "float counter() { static float n = 10; n += 1; return n; }"
    out = run("float a = counter();\nfloat b = counter();\nreturn float4(a, b, counter(), 1);", header)
    assert out[0, 0].tolist() == [11, 12, 13, 1]


def test_stores_into_swizzles_matrix_elements_indices_and_members():
    header = "struct S { float2 p; float q; };"
    body = (
        "float4 v = 0; v.zx = float2(1, 2); v.y += 3;\n"
        "float3x3 m = 0; m._12_31 = float2(5, 6); m[2][2] = 7; m[0].x = 8;\n"
        "float a[4] = { 0, 0, 0, 0 }; int k = (int)(uv.x * 8.0) % 4; a[k] = 9;\n"
        "S s; s.p = float2(0, 0); s.q = 1; s.p.y = 11;\n"
        "return float4(v.x + v.y * 10 + v.z * 100, m[0][1] + m[2][0] * 10 + m[2][2] * 100 + m[0][0] * 1000,"
        " a[0] + a[1] * 2 + a[2] * 3 + a[3] * 4, s.p.y + s.q);"
    )
    out = run(body, header, profile="ps_3_0")
    assert out[0, 0, :2].tolist() == [132, 5 + 60 + 700 + 8000]
    assert row(out, 2).tolist() == [9, 18, 27, 36, 9, 18, 27, 36]
    assert out[0, 0, 3] == 12


def test_a_dynamic_index_reads_the_selected_element_per_pixel():
    body = "float a[4] = { 10, 20, 30, 40 }; int k = (int)(uv.x * 4.0);\nfloat4 v = float4(1, 2, 3, 4);\nreturn float4(a[k], v[k], 0, 1);"
    out = run(body, profile="ps_3_0")
    assert row(out).tolist() == [10, 10, 20, 20, 30, 30, 40, 40]
    assert row(out, 1).tolist() == [1, 1, 2, 2, 3, 3, 4, 4]


# --------------------------------------------------------------------------- arithmetic
def test_integer_division_and_modulo_truncate_toward_zero():
    body = "int a = -7; int b = 2;\nreturn float4(a / b, a % b, 7 / -2, 7 % -2);"
    assert run(body, profile="ps_3_0")[0, 0].tolist() == [-3, -1, -3, 1]


def test_float_modulo_and_fmod_keep_the_sign_of_the_dividend():
    body = "float a = -7.5 + uv.x * 0.0; float b = 2;\nreturn float4(a % b, fmod(a, b), fmod(7.5, -2.0), fmod(a, -b));"
    assert run(body)[0, 0].tolist() == [-1.5, -1.5, 1.5, -1.5]


def test_conversion_to_int_truncates_toward_zero():
    body = "float f = -2.75 + uv.x * 0.0;\nint i = (int)f; int j = (int)(-f);\nreturn float4(i, j, (int)0.999, 1);"
    assert run(body)[0, 0].tolist() == [-2, 2, 0, 1]


# --------------------------------------------------------------------------- intrinsics with outputs
def test_sincos_modf_and_frexp_write_their_outputs():
    body = (
        "float s, c; sincos(0.5, s, c);\nfloat ip; float fr = modf(-2.75, ip);\n"
        "float e; float m = frexp(12.0, e);\nreturn float4(s - sin(0.5) + c - cos(0.5), fr * 10 + ip, m, e);"
    )
    out = run(body)[0, 0]
    assert out[0] == 0
    assert out[1] == pytest.approx(-7.5 - 2)
    assert out[2:].tolist() == [0.75, 4]  # 12 = 0.75 * 2^4


# --------------------------------------------------------------------------- mul
MUL_HEADER = "static const float2x3 M = { 1, 2, 3, 4, 5, 6 };\nstatic const float3x2 N = { 1, 0, 0, 1, 1, 1 };"


@pytest.mark.parametrize(
    ("expression", "expected"),
    [
        ("mul(2.0, 3.0)", [6, 6, 6, 6]),
        ("mul(2.0, float3(1, 2, 3)).xyzz", [2, 4, 6, 6]),
        ("mul(float3(1, 2, 3), 2.0).xyzz", [2, 4, 6, 6]),
        ("mul(float3(1, 2, 3), float3(4, 5, 6))", [32, 32, 32, 32]),
        ("mul(2.0, M)[1].xyzz", [8, 10, 12, 12]),
        ("mul(M, 2.0)[0].xyzz", [2, 4, 6, 6]),
        ("float4(mul(float2(1, 1), M), 0)", [5, 7, 9, 0]),  # row vector times matrix
        ("float4(mul(M, float3(1, 0, 1)), 0, 0)", [4, 10, 0, 0]),  # matrix times column vector
        ("float4(mul(M, N)[0], mul(M, N)[1])", [4, 5, 10, 11]),  # (2x3)(3x2) = 2x2
    ],
)
def test_mul_in_every_shape(expression: str, expected: list[float]):
    assert run(f"return {expression};", MUL_HEADER)[0, 0].tolist() == expected


def test_matrix_constants_are_read_column_major_from_registers():
    header = "float2x2 R : register(c0);"
    b = build(pixel_shader("return float4(R[0], R[1]);", header))
    # c0 holds the first column, c1 the second; not settable through metadata, so poke registers.
    from shazzam.compiler.back.reference import Registers, evaluate

    regs = Registers()
    regs.c[0] = [1, 2, 0, 0]
    regs.c[1] = [3, 4, 0, 0]
    out = evaluate(b.compilation.module, (2, 2), regs).color
    assert out[0, 0].tolist() == [1, 3, 2, 4]


# --------------------------------------------------------------------------- derivatives and sampling
def test_ddx_of_uv_x_is_one_pixel_and_ddy_of_uv_y_is_positive():
    out = run("return float4(ddx(uv.x), ddy(uv.y), ddx(uv.y), fwidth(uv.x));", profile="ps_3_0")
    assert np.allclose(out[..., 0], 1 / W) and np.allclose(out[..., 1], 1 / H)
    assert np.allclose(out[..., 2], 0) and np.allclose(out[..., 3], 1 / W)


def test_derivatives_at_the_edge_of_an_odd_size_see_helper_pixels_beyond_it():
    # A GPU shades whole 2x2 quads: the last column of a 7-wide render has a helper neighbour.
    out = reference(build(pixel_shader("return float4(ddx(uv.x), ddy(uv.y), 0, 1);"), "ps_3_0"), (7, 5))
    assert np.allclose(out[..., 0], 1 / 7) and np.allclose(out[..., 1], 1 / 5)


def test_derivatives_are_taken_per_2x2_quad():
    # uv.x squared: coarse ddx is the difference across the quad's top row.
    out = run("return float4(ddx(uv.x * uv.x) * 64.0, 0, 0, 1);", profile="ps_3_0")
    expected = [((x | 1) + 0.5) ** 2 - ((x & ~1) + 0.5) ** 2 for x in range(W)]
    assert np.allclose(row(out), expected)


def _levels_image() -> np.ndarray:
    """8x8 with a 2x2 checker of 0 and 1: level 0 is 0/1, level 1 and below the average 0.5."""
    y, x = np.mgrid[0:8, 0:8]
    grey = ((x + y) % 2).astype(np.float64)
    return np.stack([grey, grey, grey, np.ones_like(grey)], axis=-1)


def test_tex2dlod_reads_the_requested_mip_level():
    header = "sampler2D input : register(s0);\nfloat Level : register(c0);"
    b = build(pixel_shader("return tex2Dlod(input, float4(uv, 0, Level));", header), "ps_3_0")
    assert 0 in b.glsl.mipmapped_samplers
    image = _levels_image()
    level0 = reference(b, (8, 8), inputs={0: image}, values={"Level": 0.0})
    level1 = reference(b, (8, 8), inputs={0: image}, values={"Level": 1.0})
    half = reference(b, (8, 8), inputs={0: image}, values={"Level": 0.5})
    assert np.allclose(level0, image)
    assert np.allclose(level1[..., 0], 0.5)
    assert np.allclose(half[..., 0], 0.5 * image[..., 0] + 0.25)  # trilinear between the two


@pytest.mark.parametrize(
    ("address", "expected"),
    [("clamp", [3, 3, 3]), ("border", [0, 0, 0]), ("wrap", [0, 1, 2]), ("mirror", [3, 2, 1])],
)
def test_address_modes_outside_the_unit_square(address: str, expected: list[int]):
    # A 4-texel ramp 0..3, read a little past the right edge at texel centres 4.5, 5.5, 6.5 (of 4).
    header = "sampler2D input : register(s0);"
    b = build(pixel_shader("return tex2D(input, float2(uv.x * 2.0, 0.5));", header))
    ramp = np.zeros((1, 4, 4))
    ramp[0, :, 0] = [0, 1, 2, 3]
    ramp[..., 3] = 1
    out = reference(b, (8, 1), inputs={0: ramp}, filters={0: "nearest"}, addresses={0: address})
    assert out[0, 4:7, 0].tolist() == expected  # uv.x * 2 = 1.125, 1.375, 1.625


def test_bilinear_filtering_blends_neighbouring_texel_centres():
    header = "sampler2D input : register(s0);"
    b = build(pixel_shader("return tex2D(input, float2(0.5, 0.5));", header))
    ramp = np.zeros((1, 2, 4))
    ramp[0, :, 0] = [0.0, 1.0]
    assert reference(b, (2, 1), inputs={0: ramp})[0, 0, 0] == 0.5


# --------------------------------------------------------------------------- trace_pixel
TRACED = """float Gain : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float a = uv.x * Gain;
    float b = a;
    for (int i = 0; i < 3; i++)
        b += 0.25;
    float3 c = float3(a, b, 0);
    c.z = ddx(uv.x);
    return float4(c, 1);
}
"""


def test_trace_pixel_records_every_local_assignment_with_its_position_and_value():
    b = build(TRACED, "ps_3_0")
    color, entries = trace(b, (W, H), (5, 2), values={"Gain": 2.0})
    a = (5.5 / W) * 2
    names = [(e.name, e.line, e.column) for e in entries]
    assert names[:2] == [("a", 4, 11), ("b", 5, 11)]  # a declaration is placed at its name
    assert [e.name for e in entries].count("b") == 4  # declaration + three += in the loop
    assert [e.name for e in entries].count("i") == 4  # i = 0 and three i++
    values = {e.name: e.value for e in entries}
    assert values["a"] == pytest.approx(a)
    assert values["b"] == pytest.approx(a + 0.75)
    assert values["c"] == pytest.approx([a, a + 0.75, 1 / W])
    assert color.tolist() == pytest.approx([a, a + 0.75, 1 / W, 1])


@pytest.mark.parametrize(
    ("size", "pixel"), [((W, H), (0, 0)), ((W, H), (3, 1)), ((W, H), (6, 3)), ((W, H), (7, 2)), ((7, 5), (6, 4))]
)
def test_trace_pixel_equals_the_full_render_at_that_pixel(size: tuple[int, int], pixel: tuple[int, int]):
    b = build(TRACED, "ps_3_0")
    full = reference(b, size, values={"Gain": 3.0})
    color, _ = trace(b, size, pixel, values={"Gain": 3.0})
    assert color.tolist() == full[pixel[1], pixel[0]].tolist()


def test_trace_pixel_ignores_assignments_on_branches_the_pixel_did_not_take():
    b = build(pixel_shader("float r = 0;\nif (uv.x < 0.5) r = 1; else r = 2;\nreturn float4(r, 0, 0, 1);"))
    _, left = trace(b, (W, H), (1, 0))
    _, right = trace(b, (W, H), (6, 0))
    assert [(e.name, e.value) for e in left] == [("r", 0.0), ("r", 1.0)]
    assert [(e.name, e.value) for e in right] == [("r", 0.0), ("r", 2.0)]


# --------------------------------------------------------------------------- entry point and registers
@pytest.mark.parametrize(
    ("source", "expected"),
    [
        ("void main(float2 uv : TEXCOORD, out float4 c : COLOR) { c = float4(0.25, 0.5, uv); }", [0.25, 0.5, 0.75, 0.75]),
        ("struct O { float4 c : COLOR0; float d : DEPTH; };\nO main(float2 uv : TEXCOORD) { O o; o.c = float4(uv, 0, 1); o.d = 0.5; return o; }",
         [0.75, 0.75, 0, 1]),
        # A COLOR input is white (WPF's quad has no vertex colour); VPOS is the integer pixel.
        ("float4 main(float2 uv : TEXCOORD, float4 col : COLOR0, float2 p : VPOS) : COLOR { return float4(col.xy * 0.5, p / 8); }",
         [0.5, 0.5, 0.125, 0.125]),
        ("struct I { float2 uv : TEXCOORD0; float2 p : VPOS; };\nfloat4 main(I i) : COLOR { return float4(i.uv, i.p / 8); }",
         [0.75, 0.75, 0.125, 0.125]),
        ("float4 main(float4 uv : TEXCOORD) : COLOR { return uv; }", [0.75, 0.75, 0, 1]),  # (u, v, 0, 1)
    ],
)
def test_entry_point_inputs_and_outputs_by_semantic(source: str, expected: list[float]):
    assert reference(build(source, "ps_3_0"), (2, 2))[1, 1].tolist() == expected


def test_int_and_bool_registers_drive_loops_and_branches():
    source = (
        "int Count : register(i0);\nbool Flag : register(b0);\n"
        "float4 main(float2 uv : TEXCOORD) : COLOR\n{ float s = 0;\n for (int k = 0; k < Count; k++) s += 0.125;\n"
        " return float4(s, Flag ? 1 : 0, 0, 1); }"
    )
    b = build(source, "ps_3_0")
    assert reference(b, (1, 1), values={"Count": 3, "Flag": True})[0, 0].tolist() == [0.375, 1, 0, 1]
    assert reference(b, (1, 1), values={"Count": 0, "Flag": False})[0, 0].tolist() == [0, 0, 0, 1]


def test_float_literals_and_registers_are_the_float32_values_the_hardware_holds():
    # 0.1 is not a float32: the shader sees 0.100000001490116..., and so does the reference.
    b = build(pixel_shader("return float4(0.1, Amount, Amount - 0.1, 1);", "float Amount : register(c0);"))
    out = reference(b, (1, 1), values={"Amount": 0.1})[0, 0]
    assert out[0] == out[1] == float(np.float32(0.1)) != 0.1
    assert out[2] == 0.0
