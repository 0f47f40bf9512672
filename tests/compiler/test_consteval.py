"""Constant folding of IR expressions with HLSL's arithmetic."""

import math

import pytest
from shazzam.compiler import consteval, ir
from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.types import INT, ScalarKind, ScalarType, VectorType

F = ScalarKind.FLOAT


def folded(expr: str, pre: str = ""):
    """The folded value of `expr` (as the initializer of a local `r` of the type `auto_type`)."""
    c = compile_hlsl(f"{pre}\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{{\n{expr}\nreturn 1;\n}}\n")
    assert c.ok, [d.format() for d in c.diagnostics]
    decls = [s for s in c.module.entry.body.body if isinstance(s, ir.Declare) and s.var.name == "r"]
    return consteval.fold(decls[0].init)


@pytest.mark.parametrize(
    ("src", "value"),
    [
        ("int r = 7 / 2;", (3,)),
        ("int r = -7 / 2;", (-3,)),
        ("int r = -7 % 2;", (-1,)),
        ("int r = 7 % -2;", (1,)),
        ("float r = -7.5 % 2;", (-1.5,)),
        ("float r = fmod(-7.5, 2);", (-1.5,)),
        ("int r = 2147483647 + 1;", (-2147483648,)),
        ("uint r = 0u - 1u;", (4294967295,)),
        ("int r = (int)-2.7;", (-2,)),
        ("bool r = 2.5;", (True,)),
        ("float r = true + 1;", (2.0,)),
        ("int r = 6 & 3 | 8;", (10,)),
        ("int r = 1 << 4 >> 1;", (8,)),
        ("bool r = 1 < 2 && 3 > 4;", (False,)),
        ("int r = ~0;", (-1,)),
        ("float r = !0 ? 1.5 : 2.5;", (1.5,)),
    ],
)
def test_scalar_arithmetic_follows_hlsl(src, value):
    assert folded(src) == value


def test_vectors_splats_swizzles_and_constructors():
    assert folded("float4 r = float4(1, 2, 3, 4).wzyx * 2;") == (8.0, 6.0, 4.0, 2.0)
    assert folded("float3 r = 0.5;") == (0.5, 0.5, 0.5)
    assert folded("float2 r = (float2)float4(1, 2, 3, 4);") == (1.0, 2.0)
    assert folded("float4 r = float4(float2(1, 2), 3, 4) > 2;") == (0.0, 0.0, 1.0, 1.0)


def test_matrix_truncation_keeps_the_upper_left_block():
    assert folded("float2x2 r = (float2x2)float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);") == (1.0, 2.0, 4.0, 5.0)


def test_matrix_elements_indexing_and_members():
    assert folded("float2 r = float2x2(1, 2, 3, 4)._m10_m01;") == (3.0, 2.0)
    assert folded("float2 r = float2x2(1, 2, 3, 4)[1];") == (3.0, 4.0)
    assert folded("static const S s = {1, 2, 3};\nfloat2 r = s.b;", "struct S { float a; float2 b; };") == (2.0, 3.0)
    assert folded("float2 r = K.b;", "struct S { float a; float2 b; };\nstatic const S K = {1, 2, 3};") == (2.0, 3.0)


def test_arrays_fold_element_by_element():
    assert folded("float r = W[2];", "static const float W[3] = {0.25, 0.5, 0.25};") == (0.25,)


def test_constant_globals_fold_and_uniforms_do_not():
    assert folded("float r = K * 2;", "static const float K = 1.5;") == (3.0,)
    assert folded("float r = U * 2;", "float U = 1.5;") is None
    assert folded("float r = S * 2;", "static float S = 1.5;") is None


def test_pure_intrinsics_fold():
    assert folded("float r = dot(float3(1, 2, 3), float3(4, 5, 6));") == (32.0,)
    assert folded("float r = length(float2(3, 4));") == (5.0,)
    assert folded("float3 r = lerp(float3(0, 0, 0), float3(2, 4, 6), 0.5);") == (1.0, 2.0, 3.0)
    assert folded("float r = saturate(1.5) + frac(-0.25) + sign(-3.0);") == (0.75,)
    assert folded("float r = pow(-2, 3);") == (8.0,)  # fxc: exp2(y * log2(|x|))


def test_reading_a_pixel_input_is_not_constant():
    assert folded("float r = uv.x * 2;") is None
    assert folded("float s; sincos(1.0, s, s); float r = s;") is None


def test_float_division_by_zero_gives_infinity_not_an_exception():
    (v,) = folded("float r = 1.0 / 0.0;")
    assert math.isinf(v) and v > 0


def test_integer_division_by_zero_is_not_constant():
    assert folded("int r = 1 / 0;") is None


def test_hand_built_ir():
    two = ir.Const(INT, None, (2,))
    vec = ir.Convert(VectorType(ScalarKind.INT, 3), None, two, ir.ConvertMode.SPLAT)
    neg = ir.Unary(VectorType(ScalarKind.INT, 3), None, "-", vec)
    assert consteval.fold(neg) == (-2, -2, -2)
    as_float = ir.Convert(VectorType(F, 3), None, neg, ir.ConvertMode.KIND)
    assert consteval.fold(as_float) == (-2.0, -2.0, -2.0)
    var = ir.Variable("x", ScalarType(F), ir.VarKind.LOCAL)
    assert consteval.fold(ir.VarRef(var.type, None, var)) is None


def test_sqrt_rsqrt_and_log_take_the_absolute_value_as_fxc_compiles_them():
    assert folded("float r = sqrt(-4);") == (2.0,)
    assert folded("float r = rsqrt(-4);") == (0.5,)
    assert folded("float r = log2(-8);") == (3.0,)
    (v,) = folded("float r = log(0);")
    assert v == -math.inf
