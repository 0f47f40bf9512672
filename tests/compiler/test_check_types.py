"""Type names, implicit and explicit conversions, constructors and initializer lists."""

from check_helpers import located, shader
from shazzam.compiler import ir
from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.ir_walk import statements
from shazzam.compiler.types import (
    ArrayType,
    MatrixType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    VectorType,
)

F = ScalarKind.FLOAT


def local(c, name: str) -> ir.Declare:
    """The first declaration of `name` anywhere in main."""
    assert c.ok, [d.format() for d in c.diagnostics]
    found = next((s for s in statements(c.module.entry.body) if isinstance(s, ir.Declare) and s.var.name == name), None)
    assert found is not None, name
    return found


def test_vector_and_matrix_templates_and_aliases_name_builtin_types():
    c = shader("vector<float, 3> v = 1; matrix<half, 2, 3> m = 0; dword d = 1; min16float q = 1;"
               " half4 h = 0; vector w = 0; matrix n = 0; return 1;")
    assert local(c, "v").var.type == VectorType(F, 3)
    assert local(c, "m").var.type == MatrixType(ScalarKind.HALF, 2, 3)
    assert local(c, "d").var.type == ScalarType(ScalarKind.UINT)
    assert local(c, "q").var.type == ScalarType(F)
    assert local(c, "h").var.type == VectorType(ScalarKind.HALF, 4)
    assert local(c, "w").var.type == VectorType(F, 4)
    assert local(c, "n").var.type == MatrixType(F, 4, 4)


def test_unknown_type_in_constructor_is_an_undeclared_identifier():
    c = shader("float4 x = floa4(1, 0, 0, 1);\nreturn x;")
    assert located(c) == [(4, 12, "X3004", "undeclared identifier 'floa4'")]


def test_typedef_and_struct_names_become_types():
    c = shader("Color3 c = 1; Pair p = {1, 2}; return p.a + c.x;",
               "typedef float3 Color3;\nstruct Pair { float a; float b; };")
    assert local(c, "c").var.type == VectorType(F, 3)
    assert isinstance(local(c, "p").var.type, StructType)


def test_array_sizes_fold_constant_expressions_and_unsized_arrays_take_the_initializer_length():
    c = shader("float a[N * 2]; float b[] = {1, 2, 3}; float2 d[] = {1, 2, 3, 4}; a[0] = 1; return b[2];",
               "static const int N = 2;")
    assert local(c, "a").var.type == ArrayType(ScalarType(F), 4)
    assert local(c, "b").var.type == ArrayType(ScalarType(F), 3)
    assert local(c, "d").var.type == ArrayType(VectorType(F, 2), 2)


def test_an_unsized_array_takes_its_length_from_an_initializer_that_calls_functions():
    # the count of the list's values checks it once more, quietly: a call in it used to crash that pass
    c = shader("float b[] = { f(uv.x), g(), 3 }; return b[1];", "float f(float x) { return x * 2; }\n"
               "float g(float x = 1) { return x; }")
    assert local(c, "b").var.type == ArrayType(ScalarType(F), 3)
    assert [d.code for d in c.diagnostics] == []


def test_the_types_of_type_words_are_the_shared_values_of_compiler_types():
    from shazzam.compiler.front.typenames import BUILTIN_TYPES
    from shazzam.compiler.types import SCALARS, matrix_type, vector_type

    assert BUILTIN_TYPES["float"] is SCALARS[F] and BUILTIN_TYPES["dword"] is SCALARS[ScalarKind.UINT]
    assert BUILTIN_TYPES["half3"] is vector_type(ScalarKind.HALF, 3)
    assert BUILTIN_TYPES["float2x3"] is matrix_type(F, 2, 3) and BUILTIN_TYPES["matrix"] is matrix_type(F, 4, 4)


def test_non_constant_array_size_is_an_error():
    c = shader("float a[n];\nreturn 1;", "float n;")
    assert located(c) == [(4, 9, "X3058", "array dimensions must be literal scalar expressions")]


def test_sampler_and_sampler_state_are_generic_samplers_tex2d_accepts():
    c = compile_hlsl("sampler s1 : register(s0);\nSamplerState s2 : register(s1);\n"
                     "float4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(s1, uv) + tex2D(s2, uv); }")
    assert c.ok
    assert [v.type for v in c.module.globals] == [SamplerType(SamplerDim.GENERIC)] * 2


def test_scalar_to_vector_is_a_splat():
    init = local(shader("float f = uv.x; float4 v = f; return v;"), "v").init
    assert isinstance(init, ir.Convert) and init.mode is ir.ConvertMode.SPLAT
    assert init.type == VectorType(F, 4)


def test_literal_splat_folds_into_a_constant():
    init = local(shader("float3 v = 2; return 1;"), "v").init
    assert isinstance(init, ir.Const) and init.value == (2.0, 2.0, 2.0)


def test_implicit_truncation_converts_and_warns_at_the_expression():
    c = shader("float4 v = uv.xyxy;\nfloat2 t = v;\nreturn t.xyxy;")
    init = local(c, "t").init
    assert isinstance(init, ir.Convert) and init.mode is ir.ConvertMode.TRUNCATE
    assert located(c) == [(5, 12, "X3206", "implicit truncation of vector type")]


def test_explicit_truncation_does_not_warn():
    c = shader("float4 v = uv.xyxy; float3 t = (float3)v; return t.xyzx;")
    assert c.ok and c.warnings == []
    init = local(c, "t").init
    assert isinstance(init, ir.Convert) and init.explicit and init.mode is ir.ConvertMode.TRUNCATE


def test_widening_a_vector_is_an_error():
    c = shader("float2 v = uv;\nfloat3 w = v;\nreturn 1;")
    assert located(c) == [(5, 12, "X3017", "cannot implicitly convert from 'float2' to 'float3'")]


def test_widening_cast_is_an_error_too():
    c = shader("float3 w = (float3)uv;\nreturn 1;")
    assert located(c) == [(4, 12, "X3017", "cannot convert from 'float2' to 'float3'")]


def test_kind_change_keeps_the_shape():
    init = local(shader("int3 i = int3(uv.x, 2, 3); float3 f = i; return f.xyzz;"), "f").init
    assert isinstance(init, ir.Convert) and init.mode is ir.ConvertMode.KIND


def test_float4_and_float2x2_reshape_into_each_other():
    c = shader("float4 v = uv.xyxy; float2x2 m = v; float4 w = m; return w;")
    assert local(c, "m").init.mode is ir.ConvertMode.RESHAPE
    assert local(c, "w").init.mode is ir.ConvertMode.RESHAPE


def test_float1_and_float_reshape():
    c = shader("float1 a = uv.x; float b = a; return b;")
    assert local(c, "a").init.mode is ir.ConvertMode.RESHAPE
    assert local(c, "b").init.mode is ir.ConvertMode.RESHAPE


def test_matrix_truncation_keeps_the_upper_left_block_with_a_warning():
    c = shader("float4x4 m = 1; float3x3 n = m; return 1;")
    assert local(c, "n").init.mode is ir.ConvertMode.TRUNCATE
    assert [d.code for d in c.warnings] == ["X3206"]


def test_constructor_flattens_its_arguments():
    init = local(shader("float3 rgb = uv.xyx; float4 c = float4(rgb, 1); return c;"), "c").init
    assert isinstance(init, ir.Construct) and [a.type for a in init.args] == [VectorType(F, 3), ScalarType(F)]


def test_constructor_converts_argument_kinds():
    init = local(shader("int i = 2; float2 c = float2(i, uv.x); return c.xyxy;"), "c").init
    assert isinstance(init, ir.Construct)
    assert all(a.type.kind is F for a in init.args)


def test_constructor_with_wrong_component_count_is_x3014():
    c = shader("float4 c = float4(uv, 1);\nreturn c;")
    assert located(c) == [(4, 12, "X3014", "incorrect number of arguments to numeric-type constructor")]


def test_matrix_constructor_from_a_bigger_matrix_is_a_cast():
    init = local(shader("float4x4 m = 1; float3x3 n = float3x3(m); return 1;"), "n").init
    assert isinstance(init, ir.Convert) and init.mode is ir.ConvertMode.TRUNCATE and init.explicit


def test_single_scalar_constructor_splats():
    init = local(shader("float4 c = float4(uv.x); return c;"), "c").init
    assert isinstance(init, ir.Convert) and init.mode is ir.ConvertMode.SPLAT


def test_struct_constructor_is_rejected():
    c = shader("S s = S(1);\nreturn 1;", "struct S { float a; };")
    assert [(line, code) for line, _, code, _ in located(c)] == [(4, "X3037")]


def test_initializer_list_fills_a_vector():
    init = local(shader("float4 c = {uv, 0, 1}; return c;"), "c").init
    assert isinstance(init, ir.Construct) and init.type == VectorType(F, 4) and len(init.args) == 3


def test_nested_initializer_lists_fill_matrices_arrays_and_structs_leaf_by_leaf():
    c = shader("float2x2 m = {{1, 2}, {3, 4}}; float2 a[2] = {1, 2, 3, 4};"
               " S s = {uv, 3, {4, 5}}; return 1;",
               "struct S { float3 p; float2 q; };")
    m = local(c, "m").init
    assert isinstance(m, ir.Construct) and m.type == MatrixType(F, 2, 2)
    a = local(c, "a").init
    assert isinstance(a, ir.Construct) and len(a.args) == 2 and all(x.type == VectorType(F, 2) for x in a.args)
    s = local(c, "s").init
    assert isinstance(s, ir.Construct) and [x.type for x in s.args] == [VectorType(F, 3), VectorType(F, 2)]


def test_initializer_items_may_straddle_elements():
    a = local(shader("float2 a[2] = {uv.x, uv, 1}; return 1;"), "a").init
    assert isinstance(a, ir.Construct)
    first = a.args[0]
    assert isinstance(first, ir.Construct) and isinstance(first.args[1], ir.Swizzle)
    assert first.args[1].components == (0,)


def test_initializer_with_wrong_count_is_an_error():
    c = shader("float3 v = {1, 2};\nreturn 1;")
    assert [(line, col, code) for line, col, code, _ in located(c)] == [(4, 12, "X3017")]


def test_zero_cast_of_a_struct_converts_the_scalar_to_every_field():
    init = local(shader("S s = (S)0; return s.c;", "struct S { float4 c; float2 d; int n; };"), "s").init
    assert isinstance(init, ir.Construct) and isinstance(init.type, StructType)
    assert [a.type for a in init.args] == [VectorType(F, 4), VectorType(F, 2), ScalarType(ScalarKind.INT)]


def test_a_vector_cast_to_an_array_gives_its_components_in_order():
    # the DirectX SDK's skinning code: `int IndexArray[4] = (int[4])In.BlendIndices;`
    c = shader("float4 w = uv.xyxy; int n[4] = (int[4])w; float2 p[2] = (float2[2])w; return n[1] + p[1].x;")
    ints, pairs = local(c, "n").init, local(c, "p").init
    assert ints.type == ArrayType(ScalarType(ScalarKind.INT), 4) and len(ints.args) == 4
    assert [a.operand.components for a in ints.args] == [(0,), (1,), (2,), (3,)]
    assert [a.components for a in pairs.args] == [(0, 1), (2, 3)]


def test_a_vector_cast_to_an_array_of_another_size_is_x3017():
    c = shader("float4 w = 1; float a[3] = (float[3])w;\nreturn 1;")
    assert [d.code for d in c.errors] == ["X3017"]


def test_a_constructor_of_variables_takes_an_assignment_part_by_part():
    # the DirectX SDK's parallax occlusion mapping: `float4(dxSize, dx) = ddx(...)`
    c = shader("float2 size, d; float4(size, d) = float4(uv, uv * 2);\nreturn float4(size, d);")
    assert c.ok, [x.format() for x in c.diagnostics]
    (stmt,) = [s for s in statements(c.module.entry.body) if isinstance(s, ir.ExprStmt)]
    writes = stmt.expr.exprs[:-1]
    assert [w.target.var.name for w in writes] == ["size", "d"]
    assert [w.value.components for w in writes] == [(0, 1), (2, 3)]


def test_a_constructor_target_with_an_effect_in_its_value_stays_x3025():
    c = shader("float a, b; float2(a, b) = uv++;\nreturn a;")
    assert [d.code for d in c.errors] == ["X3025"]


def test_initializer_list_for_a_sampler_is_an_error_not_a_crash():
    c = compile_hlsl("sampler2D s = {1, 2};\nfloat4 main(float2 uv : TEXCOORD) : COLOR { return 1; }")
    assert [(d.code, d.span.line, d.span.column) for d in c.errors] == [("X3017", 1, 15)]


def test_initializer_list_for_a_bad_type_reports_only_the_type():
    c = shader("vector<float, 9> v = {1, 2};\nreturn 1;")
    assert [(d.code, d.message, d.span.line) for d in c.errors] == [
        ("X3052", "vector dimension must be between 1 and 4", 4)]


def test_matrix_template_dimensions_are_checked():
    c = shader("matrix<float, 1, 8> m = 0;\nreturn 1;")
    assert [(d.code, d.message) for d in c.errors] == [("X3053", "matrix dimensions must be between 1 and 4")]


def test_void_variables_and_parameters_are_errors():
    c = compile_hlsl("void f(void x) { }\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{\nvoid v;\nreturn 1;\n}")
    assert [(d.code, d.span.line) for d in c.errors] == [("SZ0203", 1), ("SZ0203", 4)]


def test_local_struct_declared_with_a_variable():
    c = shader("struct P { float a; } p;\np.a = uv.x;\nreturn p.a;")
    assert isinstance(local(c, "p").var.type, StructType)
