"""fxc's warning X4000 (use of potentially uninitialized variable), from compiler.uninit through the driver."""

from textwrap import dedent

import pytest
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.uninit import check_uninitialized

HEAD = "sampler2D input : register(s0);\nfloat amount : register(c0);\n"  # lines 1 and 2


def uninit(code: str, profile: str = "ps_3_0") -> list[tuple[int, int, str]]:
    """(line, column, message) of each X4000 warning; the shader must otherwise compile cleanly."""
    c = compile_hlsl(HEAD + dedent(code), "Uninit.fx", profile=profile)
    assert c.ok, [d.format() for d in c.errors]
    others = [d.format() for d in c.warnings if d.code != "X4000"]
    assert not others, others
    return [(d.span.line, d.span.column, d.message) for d in c.warnings if d.code == "X4000"]


def msg(name: str) -> str:
    return f"use of potentially uninitialized variable ({name})"


# --------------------------------------------------------------------------- straight-line code
def test_a_local_read_before_any_assignment_warns_at_the_read():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            return c * 2;
        }
        """) == [(6, 12, msg("c"))]


def test_a_declaration_with_an_initializer_assigns():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c = 0;
            float k = c.x;
            return c + k;
        }
        """) == []


def test_an_assignment_before_the_read_assigns():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            c = tex2D(input, uv);
            return c;
        }
        """) == []


def test_each_variable_is_warned_about_once_at_its_first_read():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float a;
            float b;
            float x = a + b;
            return a + b + x;
        }
        """) == [(7, 15, msg("a")), (7, 19, msg("b"))]


def test_a_compound_assignment_reads_its_target():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 sum;
            sum += tex2D(input, uv);
            return sum;
        }
        """) == [(6, 5, msg("sum"))]


# --------------------------------------------------------------------------- components
def test_a_vector_with_an_unassigned_component_warns_where_it_is_read_whole():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            c.rgb = tex2D(input, uv).rgb;
            return c;
        }
        """) == [(7, 12, msg("c"))]


def test_reading_only_the_assigned_components_is_fine():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            c.rgb = tex2D(input, uv).rgb;
            c.a = c.r;
            return float4(c.bgr, c[3]);
        }
        """) == []


def test_a_swizzle_reaching_an_unassigned_component_warns():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float2 v;
            v.x = uv.y;
            return v.xxxx + v.yyyy;
        }
        """) == [(7, 21, msg("v"))]


def test_sincos_assigns_its_out_arguments_component_by_component():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float2 v;
            sincos(uv.x, v.x, v.y);
            return v.xyxy;
        }
        """) == []


def test_matrix_rows_and_elements_are_tracked_per_component():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float2x2 m;
            m[0] = uv;
            m._m10 = 1;
            float r = m[0].y + m._21;
            return r + m._22;
        }
        """) == [(9, 16, msg("m"))]


def test_arrays_are_one_unit_assigned_by_a_write_to_any_element():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float w[3];
            float u[2];
            w[0] = uv.x;
            return w[1] + u[0];
        }
        """) == [(8, 19, msg("u"))]


def test_structs_are_one_unit_assigned_by_a_write_to_any_member():
    assert uninit("""\
        struct P { float2 at; float size; };
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            P p;
            P q;
            p.at = uv;
            return p.size + q.size;
        }
        """) == [(9, 21, msg("q"))]


# --------------------------------------------------------------------------- branches
def test_an_if_without_else_does_not_assign():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            if (uv.x > amount)
                c = 1;
            return c;
        }
        """) == [(8, 12, msg("c"))]


def test_if_and_else_both_assigning_assign():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            if (uv.x > amount)
                c = 1;
            else
                c = tex2D(input, uv);
            return c;
        }
        """) == []


def test_the_branches_intersect_per_component():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            c.a = 1;
            if (uv.x > amount)
                c.rgb = 1;
            else
                c.rg = 0;
            return c.xyww + c;
        }
        """) == [(11, 21, msg("c"))]


def test_an_early_return_drops_out_of_the_merge():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            if (uv.x > amount)
                return 0;
            c = tex2D(input, uv);
            return c;
        }
        """) == []


def test_a_discarding_branch_drops_out_of_the_merge():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            if (uv.x > amount)
                c = 1;
            else
                discard;
            return c;
        }
        """) == []


def test_a_constant_condition_keeps_only_the_branch_taken():
    assert uninit("""\
        static const bool FANCY = true;
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            if (FANCY)
                c = 1;
            return c;
        }
        """) == []


def test_code_after_a_return_is_not_analysed():
    assert uninit("""\
        void f(inout float4 c)
        {
            float4 d;
            return;
            c = d;
        }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c = 1;
            f(c);
            return c;
        }
        """) == []


# --------------------------------------------------------------------------- loops
def test_a_loop_with_a_constant_trip_count_runs_its_body_at_least_once():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 last;
            float4 sum = 0;
            for (int i = 0; i < 4; i++)
            {
                last = tex2D(input, uv + i * 0.01);
                sum += last;
            }
            return sum + last;
        }
        """, profile="ps_2_0") == []


def test_a_loop_that_may_run_zero_times_does_not_assign():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 last;
            for (int i = 0; i < amount; i++)
                last = tex2D(input, uv + i * 0.01);
            return last;
        }
        """) == [(8, 12, msg("last"))]


def test_a_loop_with_a_static_trip_count_of_zero_does_not_assign():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 last;
            for (int i = 0; i < 0; i++)
                last = 1;
            return last;
        }
        """) == [(8, 12, msg("last"))]


def test_a_break_before_the_assignment_leaves_the_loop_unassigned():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            for (int i = 0; i < 4; i++)
            {
                if (uv.x > amount)
                    break;
                c = i;
            }
            return c;
        }
        """) == [(12, 12, msg("c"))]


def test_a_continue_path_joins_the_end_of_the_iteration():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            float4 d;
            for (int i = 0; i < 4; i++)
            {
                c = i;
                if (uv.x > amount)
                    continue;
                d = c;
            }
            return c + d;
        }
        """) == [(14, 16, msg("d"))]


def test_a_do_loop_runs_its_body_once_and_an_endless_loop_leaves_by_its_breaks():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float a;
            float b;
            do { a = uv.x; } while (a < amount);
            while (true)
            {
                if (uv.y > amount) { b = 1; break; }
            }
            return a + b;
        }
        """) == []


def test_a_read_in_the_first_iteration_warns_inside_the_loop():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float prev;
            float sum = 0;
            for (int i = 0; i < 3; i++)
            {
                sum += prev;
                prev = i;
            }
            return sum;
        }
        """, profile="ps_2_0") == [(9, 16, msg("prev"))]


# --------------------------------------------------------------------------- switch
def test_a_switch_without_default_does_not_assign():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float a;
            switch ((int)amount)
            {
            case 0: a = 1; break;
            case 1: a = 2; break;
            }
            return a;
        }
        """) == [(11, 12, msg("a"))]


def test_a_switch_whose_cases_all_assign_including_default_assigns():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float a;
            switch ((int)amount)
            {
            case 0: a = 1; break;
            case 1:
            default: a = 2; break;
            }
            return a;
        }
        """) == []


def test_a_switch_case_that_breaks_before_assigning_leaves_it_unassigned():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float a;
            switch ((int)amount)
            {
            case 0: break;
            default: a = 2; break;
            }
            return a;
        }
        """) == [(11, 12, msg("a"))]


# --------------------------------------------------------------------------- parameters and calls
def test_a_call_with_an_out_argument_assigns_it():
    assert uninit("""\
        void shade(float2 uv, out float4 c) { c = tex2D(input, uv); }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            shade(uv, c);
            return c;
        }
        """) == []


def test_in_and_inout_parameters_start_assigned():
    assert uninit("""\
        void brighten(inout float4 c, float by) { c += by; }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c = tex2D(input, uv);
            brighten(c, uv.x);
            return c;
        }
        """) == []


def test_an_inout_argument_is_read_by_the_call():
    assert uninit("""\
        void brighten(inout float4 c) { c += 0.1; }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            brighten(c);
            return c;
        }
        """) == [(7, 14, msg("c"))]


def test_an_out_parameter_read_before_it_is_written_warns():
    assert uninit("""\
        void twice(out float x) { x = x * 2; }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float x;
            twice(x);
            return x;
        }
        """) == [(3, 31, msg("x"))]


def test_an_out_parameter_not_assigned_on_every_path_warns_at_the_return():
    assert uninit("""\
        void pick(float2 uv, out float4 c)
        {
            if (uv.x > amount)
                return;
            c = 1;
        }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            pick(uv, c);
            return c;
        }
        """) == [(6, 9, msg("c"))]


def test_an_out_parameter_partly_assigned_at_the_end_warns_at_the_parameter():
    assert uninit("""\
        void halve(out float2 v) { v.x = 1; }
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float2 v;
            halve(v);
            return v.xyxy;
        }
        """) == [(3, 23, msg("v"))]


def test_an_out_parameter_never_assigned_is_the_checkers_error_only():
    c = compile_hlsl(HEAD + "void f(out float x) { }\nfloat4 main() : COLOR { float x; f(x); return x; }\n")
    assert [d.code for d in c.diagnostics] == ["X3508"]


# --------------------------------------------------------------------------- scope of the analysis
def test_static_locals_and_globals_are_zero_initialized():
    assert uninit("""\
        static float4 tint;
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            static float count;
            count += 1;
            return tint * count;
        }
        """) == []


def test_a_function_the_entry_point_never_calls_is_not_analysed():
    assert uninit("""\
        float4 unused() { float4 c; return c; }
        float4 main(float2 uv : TEXCOORD) : COLOR { return amount; }
        """) == []


def test_a_function_the_entry_point_calls_is_analysed():
    assert uninit("""\
        float helper(float t) { float k; if (t > 0) k = t; return k; }
        float4 main(float2 uv : TEXCOORD) : COLOR { return helper(uv.x); }
        """) == [(3, 59, msg("k"))]


def test_a_shader_with_errors_gets_no_uninitialized_warnings():
    c = compile_hlsl(HEAD + "float4 main() : COLOR { float4 c; return c + nope; }\n")
    assert [d.code for d in c.diagnostics] == ["X3004"]


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
def test_check_uninitialized_adds_warnings_to_the_given_collector(profile):
    c = compile_hlsl(HEAD + "float4 main() : COLOR { float4 c; c.x = 1; return c; }\n", profile=profile)
    found = Diagnostics()
    check_uninitialized(c.module, found)
    assert [(d.severity.value, d.code, d.span.line, d.span.column) for d in found] == [("warning", "X4000", 3, 51)]


def test_a_counting_while_loop_runs_its_body_at_least_once():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            int i = 0;
            while (i < 3)
            {
                c = i;
                i++;
            }
            return c;
        }
        """, profile="ps_2_0") == []


def test_the_body_of_a_loop_whose_condition_is_constant_false_is_not_analysed():
    assert uninit("""\
        float4 main(float2 uv : TEXCOORD) : COLOR
        {
            float4 c;
            while (false)
                c += 1;
            c = 0;
            return c;
        }
        """) == []
