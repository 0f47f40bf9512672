"""Functions (overloads, prototypes, recursion, parameters, return paths) and statements."""

from check_helpers import located
from shazzam.compiler import ir
from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.types import ScalarKind, ScalarType

MAIN = "float4 main(float2 uv : TEXCOORD) : COLOR\n"


def returned_call(c) -> ir.Expr:
    assert c.ok, [d.format() for d in c.diagnostics]
    ret = c.module.entry.body.body[-1]
    assert isinstance(ret, ir.Return)
    value = ret.value
    while isinstance(value, ir.Convert):
        value = value.operand
    return value


def test_overload_resolution_prefers_the_exact_match():
    src = "float f(float a) { return a; }\nint f(int a) { return a; }\n" + MAIN + "{ return f(2); }"
    call = returned_call(compile_hlsl(src))
    assert isinstance(call, ir.Call) and call.function.return_type == ScalarType(ScalarKind.INT)


def test_overload_resolution_prefers_a_kind_change_to_a_truncation():
    src = ("float f(float2 a) { return a.x; }\nfloat f(float4 a) { return a.x; }\n" + MAIN +
           "{ return f(uv); }")
    call = returned_call(compile_hlsl(src))
    assert str(call.function.params[0].type) == "float2"


def test_equally_good_overloads_are_ambiguous():
    src = ("float f(float a, int b) { return a; }\nfloat f(int a, float b) { return b; }\n" + MAIN +
           "{\nreturn f(1, 1);\n}")
    assert located(compile_hlsl(src)) == [(5, 8, "X3067", "'f': ambiguous function call")]


def test_no_matching_overload_is_x3013_with_fxc_wording():
    src = "float f(float a) { return a; }\n" + MAIN + "{\nreturn f(1, 2);\n}"
    c = compile_hlsl(src)
    assert located(c) == [(4, 8, "X3013", "'f': no matching 2 parameter function")]
    assert "candidate: float f(float)" in c.errors[0].notes[0][0]


def test_prototype_then_definition():
    src = "float f(float a);\n" + MAIN + "{ return f(uv.x); }\nfloat f(float b) { return b * 2; }"
    c = compile_hlsl(src)
    call = returned_call(c)
    assert call.function.body is not None and call.function.params[0].name == "b"
    assert [f.name for f in c.module.functions] == ["f", "main"]


def test_a_function_must_be_declared_before_its_use():
    src = MAIN + "{\nreturn later(uv.x);\n}\nfloat later(float a) { return a; }"
    assert located(compile_hlsl(src)) == [(3, 8, "X3004", "undeclared identifier 'later'")]


def test_declared_but_never_defined_function_is_an_error_when_called():
    src = "float f(float a);\n" + MAIN + "{ return f(uv.x); }"
    assert [code for _, _, code, _ in located(compile_hlsl(src))] == ["SZ0303"]


def test_self_recursion_is_x3500():
    src = "float f(float a) { return f(a - 1); }\n" + MAIN + "{ return f(uv.x); }"
    assert located(compile_hlsl(src)) == [(1, 7, "X3500", "'f': recursive functions not allowed")]


def test_mutual_recursion_through_a_prototype_is_x3500():
    src = ("float g(float a);\nfloat f(float a) { return g(a); }\nfloat g(float a) { return f(a); }\n" + MAIN +
           "{ return f(uv.x); }")
    assert [code for _, _, code, _ in located(compile_hlsl(src))] == ["X3500"]


def test_functions_are_ordered_callees_first_and_unused_ones_left_out():
    src = ("float unused(float a) { return a; }\nfloat inner(float a) { return a; }\n"
           "float outer(float a) { return inner(a); }\n" + MAIN + "{ return outer(uv.x); }")
    c = compile_hlsl(src)
    assert [f.name for f in c.module.functions] == ["inner", "outer", "main"]
    assert c.module.entry is c.module.functions[-1]


def test_out_and_inout_parameters_take_lvalues():
    src = ("void split(float4 c, out float3 rgb, inout float a) { rgb = c.rgb; a *= c.a; }\n" + MAIN +
           "{ float3 rgb; float a = 1; split(float4(uv, 0, 1), rgb, a); return float4(rgb, a); }")
    c = compile_hlsl(src)
    assert c.ok
    params = c.module.functions[0].params
    assert [p.direction for p in params] == [ir.Direction.IN, ir.Direction.OUT, ir.Direction.INOUT]


def test_out_argument_must_be_an_lvalue():
    src = "void f(out float a) { a = 1; }\n" + MAIN + "{\nf(uv.x + 1);\nreturn 1;\n}"
    assert located(compile_hlsl(src)) == [(4, 3, "X3025", "out parameters require l-value arguments")]


def test_out_argument_must_not_be_a_uniform():
    src = "float k;\nvoid f(out float a) { a = 1; }\n" + MAIN + "{\nf(k);\nreturn 1;\n}"
    assert [(line, col, code) for line, col, code, _ in located(compile_hlsl(src))] == [(5, 3, "X3025")]


def test_default_parameter_values_fill_missing_arguments():
    src = "float scale(float a, float k = 2) { return a * k; }\n" + MAIN + "{ return scale(uv.x); }"
    call = returned_call(compile_hlsl(src))
    assert len(call.args) == 2 and isinstance(call.args[1], ir.Const) and call.args[1].value == (2.0,)


def test_not_all_control_paths_return_a_value():
    src = "float f(float a)\n{\nif (a > 0) return a;\n}\n" + MAIN + "{ return f(uv.x); }"
    assert located(compile_hlsl(src)) == [(1, 7, "X3507", "'f': Not all control paths return a value")]


def test_if_else_and_switch_default_end_every_path():
    src = ("float f(float a) { if (a > 0) return a; else return -a; }\n"
           "float g(int i) { switch (i) { case 0: return 1; default: return 2; } }\n"
           "float h(float a) { if (a < 0) { discard; return 0; } else return a; }\n" + MAIN +
           "{ return f(uv.x) + g(1) + h(uv.y); }")
    assert compile_hlsl(src).ok


def test_discard_does_not_end_a_path_so_a_value_function_still_needs_its_return():
    # fxc: D3D's discard marks the pixel and runs on, so X3507 holds (as for wgpu's generated HLSL).
    src = "float h(float a)\n{\nif (a < 0) discard; else return a;\n}\n" + MAIN + "{ return h(uv.y); }"
    assert located(compile_hlsl(src)) == [(1, 7, "X3507", "'h': Not all control paths return a value")]
    main_only = "float4 main(float2 uv : TEXCOORD) : COLOR { discard; }"
    assert located(compile_hlsl(main_only)) == [(1, 8, "X3507", "'main': Not all control paths return a value")]


def test_endless_loops_that_return_end_every_path():
    src = ("float f(float a) { for (;;) { if (a > 1) return a; a *= 2; } }\n"
           "float g(float a) { while (true) { return a; } }\n" + MAIN + "{ return f(uv.x) + g(uv.y); }")
    assert compile_hlsl(src, profile="ps_3_0").ok


def test_a_loop_that_can_break_does_not_end_every_path():
    src = "float f(float a) { while (true) { if (a > 1) break; return a; } }\n" + MAIN + "{ return f(uv.x); }"
    assert [d.code for d in compile_hlsl(src, profile="ps_3_0").errors] == ["X3507"]


def test_return_value_converts_to_the_return_type_with_a_truncation_warning():
    src = "float f(float2 a)\n{\nreturn a;\n}\n" + MAIN + "{ return f(uv); }"
    c = compile_hlsl(src)
    assert c.ok and located(c) == [(3, 8, "X3206", "implicit truncation of vector type")]


def test_void_function_returning_a_value_and_value_function_returning_nothing():
    src = "void f() { return 1; }\nfloat g() { return; }\n" + MAIN + "{ f(); return g(); }"
    assert [(line, code) for line, _, code, _ in located(compile_hlsl(src))] == [(1, "X3079"), (2, "X3080")]


def test_void_value_cannot_initialise_a_variable():
    src = "void f() { }\n" + MAIN + "{\nfloat x = f();\nreturn x;\n}"
    assert located(compile_hlsl(src)) == [(4, 11, "X3017", "cannot implicitly convert from 'void' to 'float'")]


def test_break_and_continue_outside_loops_are_errors():
    src = MAIN + "{\nbreak;\ncontinue;\nreturn 1;\n}"
    assert [(line, col) for line, col, _, _ in located(compile_hlsl(src))] == [(3, 1), (4, 1)]


def test_break_inside_switch_and_continue_inside_loop_are_fine():
    src = MAIN + ("{ float s = 0; for (int i = 0; i < 4; i++) { if (i == 2) continue; s += i; }"
                  " switch (2) { case 2: s = 1; break; default: break; } return s; }")
    assert compile_hlsl(src).ok


def test_a_case_label_is_an_int_as_the_selector_is_so_a_huge_float_label_wraps_to_32_bits():
    # fuzz seed 20261226: `case 3.4e38f:` reached the GLSL as a 39-digit int literal the driver refused
    src = MAIN + "{ int k = uv.x * 8; switch (k) { case 3.4e38f: return 1; case -4294967295.0: return 2; } return 0; }"
    c = compile_hlsl(src)
    assert c.ok
    switch = next(s for s in c.module.entry.body.body if isinstance(s, ir.Switch))
    labels = [label for case in switch.cases for label in case.labels]
    assert all(-(1 << 31) <= label < 1 << 31 for label in labels) and labels[1] == 1


def test_case_labels_equal_after_the_wrap_are_duplicates():
    src = MAIN + "{ switch ((int)uv.x) { case 0: return 1;\ncase 4294967296.0: return 2; } return 0; }"
    assert located(compile_hlsl(src)) == [(3, 6, "X3066", "duplicate case label")]


def test_redefinition_of_a_local_in_the_same_scope():
    src = MAIN + "{\nfloat a = 1;\nfloat a = 2;\nreturn a;\n}"
    assert located(compile_hlsl(src)) == [(4, 7, "X3003", "redefinition of 'a'")]


def test_shadowing_in_a_nested_scope_is_allowed():
    src = MAIN + "{ float a = 1; { float a = 2; } return a; }"
    assert compile_hlsl(src).ok


def test_a_closed_scope_gives_back_the_names_it_hid_and_forgets_its_own():
    src = ("static float a = 5;\n" + MAIN + "{\nfloat s = a;\nfloat a = 1;\n{ float a = 2; float b = a; a = 3; }\n"
           "s += a;\n{ float a = 4; }\nreturn s + b;\n}")
    c = compile_hlsl(src)
    assert located(c) == [(9, 12, "X3004", "undeclared identifier 'b'")]
    c = compile_hlsl(src.replace(" + b;", ";"))
    body = c.module.entry.body.body
    outer_a = body[1].var
    assert body[0].init.var.kind is ir.VarKind.STATIC_GLOBAL  # the global, before the local hides it
    inner = body[2].body
    assert inner[1].init.var is inner[0].var and inner[2].expr.target.var is inner[0].var
    assert body[3].expr.value.right.var is outer_a  # after the block: the outer local again


def test_vector_if_condition_is_an_error():
    src = MAIN + "{\nif (uv) return 1;\nreturn 0;\n}"
    assert [(line, code) for line, _, code, _ in located(compile_hlsl(src))] == [(3, "X3019")]


def test_loop_attributes_and_unroll_count_reach_the_ir():
    src = MAIN + "{ float s = 0; [unroll(4)] for (int i = 0; i < 4; i++) s += i; return s; }"
    loop = compile_hlsl(src).module.entry.body.body[1]
    assert isinstance(loop, ir.For) and loop.attributes == ("unroll",) and loop.unroll_count == 4


def test_functions_called_by_global_initializers_are_kept():
    src = "float Half(float x) { return x * 0.5; }\nstatic float k = Half(3);\n" + MAIN + "{ return k; }"
    c = compile_hlsl(src)
    assert c.ok and [f.name for f in c.module.functions] == ["Half", "main"]


def test_an_out_parameter_that_is_never_assigned_is_x3508():
    src = "void f(float a, out float b, out float c)\n{\nb = a;\n}\n" + MAIN + "{ float b, c; f(1, b, c); return b; }"
    c = compile_hlsl(src)
    assert located(c) == [(1, 40, "X3508", "'f': output parameter 'c' never assigned a value")]


def test_out_parameters_written_through_swizzles_calls_or_intrinsics_count_as_assigned():
    src = ("void g(out float x) { x = 1; }\n"
           "void f(float a, out float4 v, out float s, out float k, out float co) { v.xy = a; g(k); sincos(a, s, co); }\n"
           + MAIN + "{ float4 v; float s, k, co; f(uv.x, v, s, k, co); return v + s + k + co; }")
    assert compile_hlsl(src).ok
