"""Hostile shader text through `shazzam-compile` and the pipeline: every attack ends in a located
diagnostic, quickly and in bounded memory, never a traceback, a hang or an internal error."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from shazzam.compiler.pipeline import BuildOptions, build_effect, build_file

MAIN = "float4 main(float2 uv : TEXCOORD) : COLOR { return EXPR; }\n"


def compile_cli(path: Path, timeout: float = 20) -> subprocess.CompletedProcess:
    """shazzam-compile in its own process with a time limit and a 1.5 GB address-space limit, so
    a runaway expansion fails the test instead of the machine."""
    limit = "import resource; resource.setrlimit(resource.RLIMIT_AS, (1536 << 20, 1536 << 20)); "
    code = limit + "import sys; from shazzam.compiler.cli import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.run([sys.executable, "-c", code, "--check", str(path)], capture_output=True,
                          text=True, timeout=timeout, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})  # fmt: skip


def located_error(stderr: str, path: Path, code: str) -> str:
    """The first line of stderr, checked to be `path(line,col): error code: ...`."""
    first = stderr.splitlines()[0]
    assert first.startswith(f"{path}("), stderr[:500]
    assert f"): error {code}:" in first, stderr[:500]
    assert "Traceback" not in stderr and "SZ3299" not in stderr
    return first


def test_exponential_object_macros_stop_with_a_located_error(tmp_path: Path):
    # 30 levels of `#define A B B` would make 2**30 tokens.
    defines = "".join(f"#define A{i} A{i + 1} A{i + 1}\n" for i in range(30)) + "#define A30 1\n"
    path = tmp_path / "bomb.fx"
    path.write_text(defines + MAIN.replace("EXPR", "A0"))
    done = compile_cli(path)
    assert done.returncode == 1
    assert "more than 262144 tokens" in located_error(done.stderr, path, "SZ1016")
    assert "(32," in done.stderr.splitlines()[0]  # the use of A0, in main


def test_five_thousand_chained_macros_stop_at_the_expansion_depth(tmp_path: Path):
    defines = "".join(f"#define A{i} A{i + 1} A{i + 1}\n" for i in range(5000)) + "#define A5000 1\n"
    path = tmp_path / "chain.fx"
    path.write_text(defines + MAIN.replace("EXPR", "A0"))
    done = compile_cli(path)
    assert "levels deep" in located_error(done.stderr, path, "SZ1016")


def test_exponential_function_macro_arguments_stop(tmp_path: Path):
    path = tmp_path / "args.fx"
    path.write_text("#define F(x) x x\n" + MAIN.replace("EXPR", "F(" * 40 + "1" + ")" * 40))
    done = compile_cli(path)
    located_error(done.stderr, path, "SZ1016")


def test_a_paste_that_doubles_a_token_at_every_level_stops_with_a_located_error(tmp_path: Path):
    # fuzz seed 20261228: 16 levels of pasting an argument to itself over a 7,000-digit literal
    # took a minute in a few hundred tokens; 30 levels over 100 digits would be 100 GB of text
    defines = "#define CAT(a, b) a##b\n#define X(a) CAT(a, a)\n#define D0 " + "1" * 100 + "\n"
    defines += "".join(f"#define D{i + 1} X(D{i})\n" for i in range(30))
    path = tmp_path / "paste.fx"
    path.write_text(defines + MAIN.replace("EXPR", "D30"))
    done = compile_cli(path)
    assert done.returncode == 1
    assert "pastes more than 4194304 characters" in located_error(done.stderr, path, "SZ1016")
    assert "(34," in done.stderr.splitlines()[0]  # the use of D30, in main


def test_include_of_dev_zero_is_refused_not_read(tmp_path: Path):
    path = tmp_path / "zero.fx"
    path.write_text('#include "/dev/zero"\n' + MAIN.replace("EXPR", "1"))
    done = compile_cli(path)
    assert "'/dev/zero'" in located_error(done.stderr, path, "X1507")


def test_main_file_that_is_a_device_is_refused_not_read():
    done = compile_cli(Path("/dev/zero"))
    assert done.returncode == 1
    assert done.stderr.startswith("/dev/zero(1,1): error X1507: failed to open source file: '/dev/zero' is not a regular file")


@pytest.mark.parametrize("name", ["/tmp", "itself"])
def test_include_of_a_folder_or_itself_is_a_located_error(tmp_path: Path, name: str):
    path = tmp_path / "inc.fx"
    target = "inc.fx" if name == "itself" else name
    path.write_text(f'#include "{target}"\n' + MAIN.replace("EXPR", "1"))
    build = build_file(path)
    assert not build.ok
    assert build.errors[0].location()[1:] == (1, 1)


def test_if_expression_nested_100k_deep_is_a_located_error():
    build = build_effect("#if " + "(" * 100_000 + "1" + ")" * 100_000 + "\n#endif\n" + MAIN.replace("EXPR", "1"))
    (error,) = build.errors
    assert (error.code, error.location()[1]) == ("SZ1009", 1)
    assert "nested more than 256 levels" in error.message


def test_if_arithmetic_wraps_at_64_bits_instead_of_growing():
    # 2**32 * 2**32 * ... as Python ints would take kilobytes of digits; C's intmax_t wraps to 0.
    expr = " * ".join(["4294967296"] * 20000)
    build = build_effect(f"#if ({expr}) != 0\n#error no\n#endif\n" + MAIN.replace("EXPR", "1"))
    assert build.ok, [d.format() for d in build.errors]


def test_100k_prefix_operators_are_a_nesting_error_with_a_location():
    build = build_effect(MAIN.replace("EXPR", "-" * 100_000 + "1"))
    (error,) = build.errors
    assert error.code == "SZ0100" and error.span is not None


@pytest.mark.parametrize(
    ("label", "text"),
    [
        ("nested parentheses", MAIN.replace("EXPR", "(" * 100_000 + "1" + ")" * 100_000)),
        ("nested blocks", "float4 main(float2 uv : TEXCOORD) : COLOR { " + "{" * 10_000 + "}" * 10_000 + " return 1; }"),
    ],
)
def test_deep_nesting_is_a_located_error(label: str, text: str):
    build = build_effect(text)
    assert build.errors and build.errors[0].code == "SZ0100" and build.errors[0].span is not None, label


def test_undecodable_files_are_refused_with_their_name(tmp_path: Path):
    for name, data, why in [("random.fx", bytes(range(256)) * 40, "binary file"), ("utf32.fx", MAIN.encode("utf-32"), "UTF-32"),
                            ("half.fx", b"\xff\xfe" + MAIN.encode("utf-16-le")[:-1], "half a character")]:  # fmt: skip
        path = tmp_path / name
        path.write_bytes(data)
        (error,) = build_file(path).errors
        assert error.code == "X1507" and str(path) in error.message and why in error.message


def test_random_bytes_that_are_text_give_located_errors_not_a_crash(tmp_path: Path):
    path = tmp_path / "noise.fx"
    path.write_bytes(bytes(range(1, 256)) * 40)  # no NUL: read as Windows-1252
    build = build_file(path)
    assert build.errors and all(d.span is not None for d in build.errors)
    assert build.diagnostics[0].code == "SZ0010" and not build.diagnostics[0].is_error


def test_hostile_class_names_become_identifiers():
    for raw in ["Fo\0o", "Foo\u202eBar\u200b", "Foo<summary>bar", "Foo\n/// Bar"]:
        build = build_effect(f"/// <class>{raw}</class>\n" + MAIN.replace("EXPR", "1"))
        assert build.ok and build.metadata is not None
        assert build.metadata.class_name.isidentifier() and build.metadata.class_name.isascii(), raw


def test_comment_terminators_in_tags_stay_inside_the_wrappers_comments():
    text = "/// <description>]]> */ \" <!-- --> </description>\n" + MAIN.replace("EXPR", "1")
    build = build_effect(text)
    assert build.ok and build.csharp is not None and build.vb is not None
    for code, comment in ((build.csharp, "///"), (build.vb, "'''")):
        assert "]]>" not in code and "<!--" not in code  # XML-escaped in the doc comments
        assert all(line.strip().startswith(comment) for line in code.splitlines() if "*/" in line)


def test_a_3000_term_expression_is_a_located_error_in_the_glsl_back_end():
    # The driver refuses it first (X5608: thousands of slots); the GLSL back end, given its IR,
    # still says where instead of recursing past Python's limit.
    from shazzam.compiler.back.glsl import emit_glsl
    from shazzam.compiler.diagnostics import Diagnostics
    from shazzam.compiler.driver import compile_hlsl

    text = "float4 main(float2 uv : TEXCOORD) : COLOR {\n    float x = 0;\n    x = " + " + ".join(["uv.x"] * 3000) + ";\n    return x;\n}\n"
    compilation = compile_hlsl(text)
    assert [d.code for d in compilation.errors] == ["X5608"] and compilation.module is not None
    diags = Diagnostics()
    assert emit_glsl(compilation.module, diags=diags) is None
    (error,) = diags.errors
    assert error.code == "SZ3100" and error.location()[1:] == (3, 5)
    assert "split it" in error.message


# --------------------------------------------------------------------------- issue 11's classes
@pytest.mark.parametrize(
    ("declaration", "size"),
    [("float big[1000000000000] : register(c100);", "1000000000000"), ("float4 big[1048576] : register(c0);", "1048576"),
     ("static float big[65536][65536];", "65536"), ("float big[65537];", "65537"), ("float big[0];", "0")],
)
def test_giant_arrays_are_x3059_at_their_size(declaration: str, size: str):
    text = declaration + "\n" + MAIN.replace("EXPR", "1")
    (error,) = build_effect(text).errors
    assert error.code == "X3059" and "between 1 and 65536" in error.message
    assert error.location()[1:] == (1, text.index(size) + 1)


def test_a_uniform_larger_than_its_register_file_is_x4507_at_its_size():
    text = "float4 big[300];\n" + MAIN.replace("EXPR", "big[0]")
    (error,) = build_effect(text, options=BuildOptions(profile="ps_3_0")).errors
    assert error.code == "X4507" and "(224)" in error.message and error.location()[1:] == (1, 12)


@pytest.mark.parametrize("declaration", ["float4x3 bones[26];", "float4 big[60000] : register(c100);"])
def test_an_unread_uniform_larger_than_its_register_file_only_warns_as_fxc_drops_it(declaration: str):
    # an effect file's vertex-shader matrices beside the pixel shader fxc compiles (DirectX SDK's
    # LocalDeformablePRT): fxc builds the pixel shader, the array gets no register
    text = declaration + "\n" + MAIN.replace("EXPR", "1")
    build = build_effect(text, options=BuildOptions(bytecode=True))
    assert build.ok and build.bytecode is not None and not build.metadata.constants
    (warning,) = [d for d in build.diagnostics if d.code == "SZ0102"]
    assert "nothing reads it" in warning.message and warning.location()[1:] == (1, text.index("[") + 2)


@pytest.mark.parametrize("register", ["s2147483648", "c99999999999999999999", "c224", "b16", "s" + "9" * 5000])
def test_register_numbers_past_the_file_are_x4507_at_the_register(register: str):
    kind = {"s": "sampler2D", "c": "float", "b": "bool"}[register[0]]
    use = "tex2D(r, uv)" if kind == "sampler2D" else "r"
    text = f"{kind} r : register({register});\n" + MAIN.replace("EXPR", use)
    (error,) = build_effect(text, options=BuildOptions(profile="ps_3_0")).errors
    assert error.code == "X4507" and error.location()[1:] == (1, text.index("register") + 1)


def test_an_unread_uniform_past_the_file_only_warns_and_gets_no_register():
    text = "float k : register(c4000);\n" + MAIN.replace("EXPR", "1")
    build = build_effect(text)
    assert build.ok and build.glsl is not None and build.glsl.constant_count == 0
    assert any(d.code == "SZ0102" and d.location()[1:] == (1, 11) for d in build.diagnostics)


def test_thousands_of_unread_uniforms_leave_registers_to_the_read_ones():
    text = "".join(f"float g{i};\n" for i in range(3000)) + MAIN.replace("EXPR", "g2 + g2999")
    build = build_effect(text)
    assert build.ok, [d.format() for d in build.errors]


def test_an_8192_digit_literal_built_by_macros_is_a_warning_not_a_traceback():
    # Each level doubles the digits by pasting: 2**13 = 8192 of them.
    defines = "#define CAT(a, b) a##b\n#define X(a) CAT(a, a)\n#define D0 1\n" + "".join(
        f"#define D{i + 1} X(D{i})\n" for i in range(13))
    build = build_effect(defines + MAIN.replace("EXPR", "D13"))
    assert build.ok
    (warning,) = [d for d in build.diagnostics if d.code == "SZ0202"]
    assert "of more than 64 bits" in warning.message and warning.span is not None


@pytest.mark.parametrize("literal", ["1" * 8192, "0x" + "f" * 8192, "0" + "7" * 8192, "1" * 8192 + ".5"])
def test_literals_of_any_length_lex(literal: str):
    build = build_effect(MAIN.replace("EXPR", literal))
    assert build.ok and all(d.span is not None for d in build.diagnostics)


def test_character_references_of_any_length_stay_as_written():
    text = "/// <summary>&#" + "9" * 5000 + ";</summary>\nfloat k : register(c0);\n" + MAIN.replace("EXPR", "k")
    build = build_effect(text)
    assert build.ok and build.metadata is not None and build.metadata.constants[0].summary.startswith("&#999")


def test_a_missing_entry_point_is_located_at_the_end_of_the_file():
    (error,) = build_effect("float f(float x) { return x; }\n").errors
    assert error.code == "X3501" and error.location()[1:] == (2, 1)


def test_a_discard_as_the_last_statement_is_x3507_not_a_glsl_failure():
    text = "float4 main(float2 uv : TEXCOORD) : COLOR { if (uv.x > 0.5) return 1; discard; }\n"
    (error,) = build_effect(text, options=BuildOptions(profile="ps_3_0")).errors
    assert error.code == "X3507" and error.span is not None


def test_far_too_many_instruction_slots_are_x5608_before_any_glsl():
    cases = "".join(f"case {i}: r = {i}; break;\n" for i in range(1000))  # Mesa took 25 s on its GLSL
    text = f"float4 main(float2 uv : TEXCOORD) : COLOR {{ float r = 0; [branch] switch ((int)(uv.x * 8)) {{\n{cases} }} return r; }}\n"
    build = build_effect(text, options=BuildOptions(profile="ps_3_0"))
    (error,) = build.errors
    assert error.code == "X5608" and error.span is not None and build.glsl is None


def test_no_diagnostic_in_the_compiler_is_written_without_a_span():
    """Every `diags.error/warning(...)` call in compiler/ passes a span, except those whose cause is
    an API argument rather than the user's text (an unknown profile or target passed by a caller)."""
    import ast as pyast

    allowed = {("front/check.py", "SZ0001"), ("effect.py", "W_TARGET")}  # BuildOptions, not the source
    root = Path(__file__).resolve().parents[2] / "compiler"
    unlocated = []
    for path in root.rglob("*.py"):
        for node in pyast.walk(pyast.parse(path.read_text())):
            if (isinstance(node, pyast.Call) and isinstance(node.func, pyast.Attribute)
                    and node.func.attr in ("error", "warning") and len(node.args) >= 3
                    and isinstance(node.args[2], pyast.Constant) and node.args[2].value is None):  # fmt: skip
                code = node.args[0].value if isinstance(node.args[0], pyast.Constant) else pyast.unparse(node.args[0])
                if (str(path.relative_to(root)), code) not in allowed:
                    unlocated.append(f"{path.relative_to(root)}:{node.lineno} {code}")
    assert not unlocated
