"""What emit_glsl reports next to the source (the runtime's contract) and how it fails."""

import numpy as np
import pytest
from glsl_harness import compile_glsl, render, uv_grid
from shazzam.compiler.back.glsl import emit_glsl
from shazzam.compiler.diagnostics import CompileError, Diagnostics
from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.types import SamplerDim

U, V = uv_grid()


def test_abi_declarations_and_register_counts():
    sh = compile_glsl("sampler2D input : register(s0); sampler2D other : register(s2); float4 tint : register(c5);"
                      "float4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(input, uv) * tint + tex2D(other, uv); }",
                      profile="ps_2_0")  # fmt: skip
    assert sh.source.startswith("#version 330 core\n")
    for line in ("in vec2 shz_uv;", "out vec4 shz_color;", "uniform vec4 shz_c[6];", "uniform sampler2D shz_s0;",
                 "uniform sampler2D shz_s2;"):  # fmt: skip
        assert line in sh.source.splitlines()
    assert (sh.constant_count, sh.int_count, sh.bool_count) == (6, 0, 0)
    assert sh.samplers == {0: SamplerDim.D2, 2: SamplerDim.D2}
    assert sh.mipmapped_samplers == frozenset()
    assert not sh.uses_vpos and not sh.uses_derivatives


def test_bool_vectors_take_one_float_register_each_as_the_checker_assigns():
    # bool vectors live in c registers (one per vector, like a float vector): element 1 of a bool2[2]
    # at c0 is c1, and a struct's field after a bool3 starts one register on.
    sh = compile_glsl("bool2 flags[2] : register(c0); struct S { bool3 a; float b; }; S s : register(c2);"
                      "float4 main(float2 uv : TEXCOORD) : COLOR { return flags[1].x ? s.b : 0; }",
                      profile="ps_3_0")  # fmt: skip
    assert sh.constant_count == 4
    assert "notEqual(shz_c[1].xy, vec2(0.0))" in sh.source and "shz_c[3].x" in sh.source


def test_samplers_read_with_lod_bias_or_gradients_are_mipmapped():
    sh = compile_glsl("sampler2D a : register(s0); sampler2D b : register(s1); sampler2D c : register(s2);"
                      "sampler2D d : register(s3); float4 main(float2 uv : TEXCOORD) : COLOR {"
                      "return tex2Dlod(a, float4(uv, 0, 1)) + tex2Dbias(b, float4(uv, 0, 1)) + tex2D(c, uv)"
                      "+ tex2Dgrad(d, uv, ddx(uv), ddy(uv)); }")  # fmt: skip
    assert sh.mipmapped_samplers == frozenset({0, 1, 3})
    assert sh.uses_derivatives


def test_3d_and_cube_samplers_get_their_glsl_types():
    sh = compile_glsl("sampler3D v : register(s0); samplerCUBE e : register(s1); sampler g : register(s2);"
                      "float4 main(float2 uv : TEXCOORD) : COLOR { return tex3D(v, float3(uv, 0.5))"
                      "+ texCUBE(e, float3(uv, 1)) + tex2D(g, uv); }")  # fmt: skip
    assert sh.samplers == {0: SamplerDim.D3, 1: SamplerDim.CUBE, 2: SamplerDim.D2}
    assert "uniform sampler3D shz_s0;" in sh.source and "uniform samplerCube shz_s1;" in sh.source


def test_ps_3_0_int_and_bool_registers():
    sh = compile_glsl("int n : register(i2); bool on : register(b1); int2 pair : register(i0);"
                      "float4 main(float2 uv : TEXCOORD) : COLOR { return float4(n, on, pair); }")  # fmt: skip
    assert (sh.int_count, sh.bool_count) == (3, 2)
    img = render(sh, ints=[[7, 8, 0, 0], [0, 0, 0, 0], [5, 0, 0, 0]], bools=[0, 1])
    np.testing.assert_array_equal(img[0, 0], [5, 1, 7, 8])


def test_float_uniforms_read_their_register_components_and_arrays_one_register_each():
    sh = compile_glsl("float f : register(c3); float2 p : register(c1); float3 q : register(c0);"
                      "float w[3] : register(c4); bool flag : register(c2); float4 main(float2 uv : TEXCOORD) : COLOR {"
                      "return float4(f + w[2] * 10, p.y, q.z, flag ? w[int(uv.x * 2)] : -1); }")  # fmt: skip
    regs = np.arange(28, dtype=float).reshape(7, 4)
    img = render(sh, constants=regs)
    np.testing.assert_array_equal(img[..., 0], 12 + 24 * 10)
    np.testing.assert_array_equal(img[..., 1], 5)
    np.testing.assert_array_equal(img[..., 2], 2)
    np.testing.assert_array_equal(img[..., 3], np.where(U < 0.5, 16, 20))


def test_hlsl_names_that_are_glsl_keywords_or_builtins_are_renamed():
    sh = compile_glsl("sampler2D input : register(s0); float mix(float output) { return output * 2; }"
                      "float4 main(float2 sample : TEXCOORD) : COLOR { float smooth = mix(sample.x);"
                      "float4 common = tex2D(input, sample); return common * smooth; }")  # fmt: skip
    img = render(sh, textures={0: np.full((2, 2, 4), 0.5)})
    np.testing.assert_allclose(img[..., 0], U, atol=1e-6)


def test_tex1d_reads_the_middle_row_and_tex2dproj_divides_by_w():
    tex = np.zeros((4, 4, 4))
    tex[..., 0] = np.arange(4)[None, :]  # column index
    tex[..., 1] = np.arange(4)[:, None]  # row index
    sh = compile_glsl("sampler1D ramp : register(s0); sampler2D t : register(s1);"
                      "float4 main(float2 uv : TEXCOORD) : COLOR { return float4(tex1D(ramp, uv.x).xy,"
                      "tex2Dproj(t, float4(uv * 0.5, 0, 0.5)).xy); }")  # fmt: skip
    img = render(sh, textures={0: tex, 1: tex})
    np.testing.assert_array_equal(img[..., 0], np.floor(U * 4))
    np.testing.assert_array_equal(img[..., 1], 2)  # row 0.5 of 4 rows: texel 2 (nearest)
    np.testing.assert_array_equal(img[..., 2], np.floor(U * 4))
    np.testing.assert_array_equal(img[..., 3], np.floor(V * 4))


def test_texture_rows_are_not_flipped():
    tex = np.zeros((8, 8, 4))
    tex[0, :, 0] = 1  # top row of the picture
    img = render(compile_glsl("sampler2D s : register(s0); float4 main(float2 uv : TEXCOORD) : COLOR"
                              "{ return tex2D(s, uv); }"), textures={0: tex})  # fmt: skip
    assert img[0, :, 0].min() == 1 and img[1:, :, 0].max() == 0


def test_what_glsl_cannot_express_is_a_diagnostic_not_a_traceback():
    comp = compile_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { int2x2 m = int2x2(1, 2, 3, int(uv.x));"
                        "return float4(m[0], m[1]); }", "Bad.fx", profile="ps_3_0")  # fmt: skip
    assert comp.module is not None and not comp.errors
    with pytest.raises(CompileError) as info:
        emit_glsl(comp.module)
    [error] = info.value.diagnostics
    assert error.code == "SZ3100" and "int2x2" in error.message
    diags = Diagnostics()
    assert emit_glsl(comp.module, diags=diags) is None
    assert [d.code for d in diags] == ["SZ3100"]


def test_an_unknown_precision_is_a_value_error_naming_the_known_ones():
    comp = compile_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { return uv.xyxy; }", "P.fx")
    with pytest.raises(ValueError, match="fp32, fp24, fp16"):
        emit_glsl(comp.module, precision="fp8")


def test_a_back_end_failure_on_a_malformed_module_is_an_internal_error_diagnostic():
    from shazzam.compiler import ir
    from shazzam.compiler.types import FLOAT, VectorType

    stray = ir.Variable("stray", FLOAT, ir.VarKind.LOCAL)  # never declared: the IR is inconsistent
    ret = ir.Return(None, ir.Convert(VectorType(FLOAT.kind, 4), None, ir.VarRef(FLOAT, None, stray), ir.ConvertMode.SPLAT))
    entry = ir.Function("main", [], VectorType(FLOAT.kind, 4), "COLOR", ir.Block(None, [ret]))
    diags = Diagnostics()
    assert emit_glsl(ir.Module(functions=[entry], entry=entry), diags=diags) is None
    [error] = diags.errors
    assert error.code == "SZ3199" and "internal error" in error.message
