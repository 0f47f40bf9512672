"""Dead stores are left out of the GLSL, and a product by a literal zero is zero (fxc's folding):
what the GL driver compiles is no bigger than what fxc would keep."""

import numpy as np
from glsl_harness import compile_glsl, render, uv_grid
from shazzam.compiler.deadcode import dead_stores
from shazzam.compiler.driver import compile_hlsl

U, V = uv_grid()


def _entry_dead_count(hlsl: str) -> int:
    comp = compile_hlsl(hlsl, "Test.fx", profile="ps_3_0")
    assert comp.module is not None and not [d for d in comp.diagnostics if d.is_error]
    return len(dead_stores(comp.module.entry.body))


def test_a_long_chain_cut_off_by_a_product_by_zero_leaves_no_chain_in_the_glsl():
    # A fuzzed shader of this shape (9,000 links) took Mesa 17 s and 4.5 GB to compile.
    chain = "\n".join(f"float v{i} = v{i - 1} * 0.5;" for i in range(1, 400))
    hlsl = (f"float4 main(float2 uv : TEXCOORD) : COLOR {{ float v0 = uv.x; {chain}\n"
            "float z = v399 * 0.0; return float4(z + uv.y, 0, 0, 1); }")  # fmt: skip
    sh = compile_glsl(hlsl)
    assert sh.source.count(" * 0.5") == 0
    assert "l_v399 = 0.0;" in sh.source
    got = render(sh, (8, 8))
    np.testing.assert_allclose(got[..., 0], V, atol=1 / 255)


def test_a_product_by_zero_is_zero_even_where_the_other_side_is_not_a_number():
    sh = compile_glsl("float4 main(float2 uv : TEXCOORD) : COLOR { float nan = sqrt(uv.x - 2);"
                      "return float4(nan * float2(0, 0), uv.x * 0, 1); }")  # fmt: skip
    got = render(sh, (8, 8))
    np.testing.assert_array_equal(got[..., :3], 0)


def test_an_overwritten_initialiser_is_dead_and_its_declaration_stays():
    hlsl = "float4 main(float2 uv : TEXCOORD) : COLOR { float a = uv.x * 3; a = uv.y; return a; }"
    assert _entry_dead_count(hlsl) == 1
    sh = compile_glsl(hlsl)
    assert "l_a = 0.0;" in sh.source and "* 3.0" not in sh.source
    np.testing.assert_allclose(render(sh, (8, 8))[..., 0], V, atol=1 / 255)


def test_stores_read_later_in_loops_branches_or_through_parts_are_kept():
    assert _entry_dead_count("float4 main(float2 uv : TEXCOORD) : COLOR { float a = uv.x; float s = 0;"
                             "for (int i = 0; i < 3; i++) s += a; return s; }") == 0  # fmt: skip
    assert _entry_dead_count("float4 main(float2 uv : TEXCOORD) : COLOR { float a = uv.x; float b = 1;"
                             "if (uv.y > 0.5) b = a; return b; }") == 0  # fmt: skip
    assert _entry_dead_count("float4 main(float2 uv : TEXCOORD) : COLOR { float2 a = uv; a.x = 1;"
                             "return a.y; }") == 0  # fmt: skip


def test_stores_with_side_effects_or_inside_branches_are_never_dropped():
    hlsl = ("void f(out float x) { x = 2; } float4 main(float2 uv : TEXCOORD) : COLOR {"
            "float a = uv.x; float b; a = b = uv.y; if (uv.x > 0.5) { float c = uv.y; c = 2; }"
            "return b; }")  # fmt: skip
    # `a = b = ...` writes b through its value; the branch's own dead store is left to the driver
    assert _entry_dead_count(hlsl) == 1  # only `float a = uv.x`


def test_after_a_return_nothing_is_live():
    hlsl = ("float4 main(float2 uv : TEXCOORD) : COLOR { float a = uv.x; float b = a;"
            "return uv.y; }")  # fmt: skip
    assert _entry_dead_count(hlsl) == 2
