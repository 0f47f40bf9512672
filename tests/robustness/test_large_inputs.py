"""Megabyte shapes (bench/large_inputs.py) at a small size, and the fixes that made their stages
linear: each still gives the answer it gave when it was quadratic. The times are in
bench/large_bench.py; nothing here is timed."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from shazzam.compiler.driver import compile_hlsl

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))

from large_inputs import SHAPES, sized  # noqa: E402

MAIN = "float4 main(float2 uv : TEXCOORD) : COLOR\n{\n"


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_every_large_shape_compiles_or_is_refused_with_a_located_error(shape: str):
    c = compile_hlsl(sized(SHAPES[shape], 16 * 1024), "Large.fx", profile="ps_3_0")
    assert all(d.span is not None for d in c.diagnostics if d.severity.value != "note")
    assert not any(d.code in ("SZ3199", "SZ3299") for d in c.diagnostics)


def arithmetic(body: str, pre: str = "") -> int:
    c = compile_hlsl(pre + MAIN + body + "\n}\n")
    assert c.slots is not None, [d.format() for d in c.diagnostics]
    return c.slots.arithmetic


def test_assignments_in_a_row_of_ifs_stay_live_when_the_result_reads_them():
    ifs = "if (uv.y > 0.5) y = x * 3; if (uv.x > 0.25) y = y * 5; if (uv.y > 0.75) y = y * 7;"
    dead = arithmetic(f"float x = uv.x; float y = 0; {ifs} return x;")
    live = arithmetic(f"float x = uv.x; float y = 0; {ifs} return y;")
    assert live == dead + 3  # the multiplies, each reaching the result through the next; fxc drops them when dead


def test_a_whole_assignment_after_the_ifs_makes_them_dead():
    ifs = "if (uv.y > 0.5) x = x * 3; if (uv.x > 0.25) x = x * 5;"
    assert arithmetic(f"float x = uv.x; {ifs} x = uv.y; return x;") < arithmetic(f"float x = uv.x; {ifs} return x;")


def overloads(n: int, call: str) -> str:
    structs = "".join(f"struct S{i} {{ float v; }};\n" for i in range(n))
    fns = "".join(f"float f(S{i} s) {{ return s.v * {i}; }}\n" for i in range(n))
    return structs + fns + MAIN + call + "\n}\n"


def returned_call(c):
    """The call main returns, under the conversion to float4."""
    value = c.module.entry.body.body[-1].value
    while not hasattr(value, "function"):
        value = value.operand
    return value


def test_a_call_with_exact_argument_types_picks_that_overload_among_many():
    c = compile_hlsl(overloads(50, "S37 s; s.v = uv.x; return f(s);"))
    assert c.ok, [d.format() for d in c.diagnostics]
    call = returned_call(c)
    assert call.function.params[0].type.name == "S37"


def test_an_exact_signature_and_a_default_parameter_are_still_ambiguous():
    pre = "float f(float a) { return a; }\nfloat f(float a, float b = 2) { return a * b; }\n"
    c = compile_hlsl(pre + MAIN + "return f(uv.x);\n}\n")
    assert [d.code for d in c.errors] == ["X3067"]


def test_a_prototype_then_its_definition_is_one_function_and_a_second_body_is_a_redefinition():
    pre = "float g(float a);\nfloat g(float a) { return a * 2; }\n"
    assert compile_hlsl(pre + MAIN + "return g(uv.x);\n}\n").ok
    again = compile_hlsl(pre + "float g(float a) { return a; }\n" + MAIN + "return g(uv.x);\n}\n")
    assert [d.code for d in again.errors] == ["X3003"] and again.errors[0].span.line == 3


def test_an_exact_user_overload_wins_over_the_intrinsic_of_its_name():
    c = compile_hlsl("float saturate(float a) { return a * 2; }\n" + MAIN + "return saturate(uv.x);\n}\n")
    assert c.ok and returned_call(c).function.name == "saturate"


def test_the_cycle_collector_is_paused_only_while_a_compile_runs():
    import gc

    states = []

    def read_file(path: Path) -> str:  # called by the preprocessor, in the middle of the compile
        states.append(gc.isenabled())
        return "static const float k = 2;\n"

    source = '#include "k.h"\n' + MAIN + "return uv.x * k;\n}\n"
    try:
        assert compile_hlsl(source, read_file=read_file).ok
        assert states == [False] and gc.isenabled()
        gc.disable()
        compile_hlsl(source, read_file=read_file)
        assert not gc.isenabled()  # a caller's own choice is left as it was
    finally:
        gc.enable()


def test_a_compile_result_is_not_left_for_the_collector_to_walk_at_its_restart():
    import gc

    from large_inputs import statements

    collections = []

    def note(phase: str, info: dict) -> None:
        if phase == "start":
            collections.append(info["generation"])

    gc.collect()
    gc.callbacks.append(note)
    try:
        compilation = compile_hlsl(statements(2000))  # some 80,000 objects, made while it was paused
    finally:
        gc.callbacks.remove(note)
    assert compilation.module is not None
    assert collections == []  # none as the collector restarts: the result went to the oldest generation


def test_each_function_names_its_locals_on_its_own_and_never_as_a_global():
    from large_inputs import functions
    from shazzam.compiler.pipeline import BuildOptions, build_effect

    pre = "static float t = 2;\nfloat a(float x) { float t2 = x * t; return t2; }\nfloat b(float x) { float t2 = x + t; return t2; }\n"
    build = build_effect(pre + MAIN + "return a(uv.x) + b(uv.y);\n}\n", options=BuildOptions(profile="ps_3_0"))
    source = build.glsl.source
    assert source.count("float l_t2 =") == 2  # the same local name in each function, not l_t2_2
    assert "float g_t" in source and "l_t =" not in source
    many = build_effect(functions(300), options=BuildOptions(profile="ps_3_0"))
    assert many.ok and all(f"float f_f{i}(float l_x)" in many.glsl.source for i in range(300))


def _while_trips(body: str) -> list[int | None]:
    from shazzam.compiler import ir
    from shazzam.compiler.ir_walk import statements
    from shazzam.compiler.loops import loop_bounds

    c = compile_hlsl(MAIN + body + "\n}\n", profile="ps_3_0")
    assert c.module is not None, [d.format() for d in c.diagnostics]
    bounds = loop_bounds(c.module)
    return [bounds.get(s) for s in statements(c.module.entry.body) if isinstance(s, ir.While)]


def test_a_while_counter_declared_far_before_its_loop_is_still_found_past_other_loops():
    body = ("float x = uv.x; float a = 0; float b = 1;\n"
            "while (b < 3) { x += 1; b += 1; }\n"  # does not touch a
            "while (a < 5) { x += 2; a += 1; }\nreturn x;")  # fmt: skip
    assert _while_trips(body) == [2, 5]


def test_a_loop_between_that_writes_the_counter_leaves_its_start_unknown():
    body = ("float x = uv.x; float a = 0;\n"
            "while (x < 3) { x += 1; a += uv.y; }\n"  # writes a: its value after is not constant
            "while (a < 5) { x += 2; a += 1; }\nreturn x;")  # fmt: skip
    assert _while_trips(body)[1] is None


def test_an_array_longer_than_gl_drivers_compile_quickly_is_refused_at_its_declaration():
    from shazzam.compiler.pipeline import BuildOptions, build_effect

    table = "static const float table[2048] = { " + ", ".join(["0.5"] * 2048) + " };\n"
    # Read at a constant index (read through a variable one, it is thousands of slots: X5608).
    build = build_effect(table + MAIN + "return uv.x * table[3];\n}\n", options=BuildOptions(profile="ps_3_0"))
    (error,) = build.errors
    assert error.code == "SZ3100" and "2048 elements" in error.message and (error.span.line, error.span.column) == (1, 20)
    fits = build_effect(table.replace("2048", "1024").replace(", 0.5" * 1024, "", 1) + MAIN + "return uv.x * table[3];\n}\n",
                        options=BuildOptions(profile="ps_3_0"))  # fmt: skip
    assert fits.glsl is not None and "[1024]" in fits.glsl.source


def test_statements_after_a_return_are_checked_but_never_emitted():
    # a megabyte of `return c;` in a row (a fuzzed Stars.fx): the GL driver's compiler crashed on
    # the fifty thousand returns the GLSL back end wrote
    from shazzam.compiler.pipeline import BuildOptions, build_effect

    body = "float4 c = float4(uv, 0, 1);\n" + "return c;\n" * 5000 + "}\n"
    build = build_effect(MAIN + body, options=BuildOptions(bytecode=True))
    assert build.ok and build.glsl.source.count("return") == 1
    assert len(build.compilation.module.entry.body.body) == 2
    broken = compile_hlsl(MAIN + "return uv.xyxy;\nreturn undefined_name;\n}\n")
    assert [d.code for d in broken.errors] == ["X3004"]  # unreachable, still checked, as fxc does
