"""The preprocessor: macros, conditionals, includes, #line, pragmas, errors, and spans through all."""

from pathlib import Path

import pytest
from shazzam.compiler.diagnostics import Diagnostics, Severity
from shazzam.compiler.front.preprocess import preprocess
from shazzam.compiler.front.tokens import Token, TokenKind
from shazzam.compiler.source import SourceFile


def memory_reader(files: dict[str, str]):
    def read(path: Path) -> str:
        try:
            return files[path.as_posix()]
        except KeyError:
            raise FileNotFoundError(path) from None

    return read


def run(text: str, files: dict[str, str] | None = None, name: str = "main.fx", **kwargs):
    diags = Diagnostics()
    tokens = preprocess(SourceFile(name, text), diags, read_file=memory_reader(files or {}), **kwargs)
    return tokens, diags


def out(text: str, files: dict[str, str] | None = None, **kwargs) -> str:
    """The token texts, space separated; asserts that nothing went wrong."""
    tokens, diags = run(text, files, **kwargs)
    assert not diags.has_errors, [d.format() for d in diags]
    return " ".join(t.text for t in tokens[:-1])


def errors(text: str, files: dict[str, str] | None = None, **kwargs) -> list[tuple[str, int, int]]:
    _, diags = run(text, files, **kwargs)
    return [(d.code, d.span.line, d.span.column) for d in diags.errors]


def find(tokens: list[Token], text: str) -> Token:
    return next(t for t in tokens if t.text == text)


# ------------------------------------------------------------------ the output stream
def test_output_has_no_newlines_or_hashes_and_ends_in_one_eof():
    tokens, _ = run("#define A 1\nfloat a = A;\n\n#if 1\nb\n#endif\n")
    kinds = [t.kind for t in tokens]
    assert TokenKind.NEWLINE not in kinds and TokenKind.HASH not in kinds
    assert kinds.count(TokenKind.EOF) == 1 and kinds[-1] is TokenKind.EOF


def test_plain_text_passes_through_with_its_own_spans():
    tokens, _ = run("float4 c;\n  return c;")
    r = find(tokens, "return")
    assert (r.span.file.name, r.span.line, r.span.column, r.span.expanded_from) == ("main.fx", 2, 3, None)


# ------------------------------------------------------------------ object-like macros
def test_object_like_macro_is_replaced():
    assert out("#define PI 3.14159\nfloat x = PI * 2;") == "float x = 3.14159 * 2 ;"


def test_an_empty_macro_expands_to_nothing():
    assert out("#define NOTHING\na NOTHING b") == "a b"


def test_macros_are_rescanned():
    assert out("#define A B + 1\n#define B 2\nA") == "2 + 1"


def test_a_macro_is_not_expanded_inside_its_own_expansion():
    assert out("#define x x + 1\nx") == "x + 1"
    assert out("#define foo bar\n#define bar foo\nfoo bar") == "foo bar"


def test_undef_removes_a_macro():
    assert out("#define A 1\nA\n#undef A\nA") == "1 A"


def test_a_different_redefinition_warns_and_takes_effect():
    tokens, diags = run("#define A 1\n#define A 2\nA")
    [w] = diags.warnings
    assert (w.code, w.span.line, w.notes[0][1].line) == ("SZ1008", 2, 1)
    assert tokens[0].text == "2"


def test_an_identical_redefinition_is_silent():
    _, diags = run("#define A (1 + 2)\n#define A (1 + 2)\nA")
    assert len(diags) == 0


def test_defines_argument_adds_command_line_macros():
    assert out("A B", defines={"A": "1 + 1", "B": ""}) == "1 + 1 1"


def test_a_function_like_command_line_macro():
    assert out("SQ(3)", defines={"SQ(x)": "((x) * (x))"}) == "( ( 3 ) * ( 3 ) )"


# ------------------------------------------------------------------ function-like macros
def test_function_like_macro_substitutes_arguments():
    assert out("#define MUL(a, b) ((a) * (b))\nMUL(x + 1, 2)") == "( ( x + 1 ) * ( 2 ) )"


def test_parenthesised_commas_stay_inside_one_argument():
    assert out("#define FIRST(a, b) a\nFIRST(f(1, 2), 3)") == "f ( 1 , 2 )"


def test_a_function_like_name_without_parentheses_is_left_alone():
    assert out("#define F(x) x\nfloat F;") == "float F ;"


def test_a_space_before_the_parenthesis_makes_an_object_like_macro():
    assert out("#define F (x) x\nF") == "( x ) x"


def test_an_invocation_may_span_lines():
    assert out("#define ADD(a, b) a + b\nADD(1,\n    2)\nnext") == "1 + 2 next"


def test_arguments_are_expanded_before_substitution():
    assert out("#define ONE 1\n#define ID(x) x\nID(ONE)") == "1"


def test_a_macro_expanding_to_a_function_like_name_takes_following_parentheses():
    assert out("#define f(x) [x]\n#define g f\ng(1)") == "[ 1 ]"


def test_nested_self_reference_through_arguments_stops():
    assert out("#define f(x) x g\n#define g f\nf(1)(2)") == "1 f ( 2 )"


def test_empty_parentheses_for_a_parameterless_macro():
    assert out("#define NOW() 42\nNOW()") == "42"


def test_wrong_argument_count_is_an_error_at_the_use():
    tokens, diags = run("#define F(a, b) a b\n\n  F(1)")
    [err] = diags.errors
    assert (err.code, err.span.line, err.span.column) == ("SZ1005", 3, 3)
    assert "takes 2 arguments, 1 given" in err.message
    assert err.notes[0][1].line == 1
    assert [t.text for t in tokens[:-1]] == ["1"]  # recovery: the missing argument is empty


def test_an_unterminated_invocation_is_an_error_and_the_text_goes_on():
    tokens, diags = run("#define F(a) a\nF(1, 2\n#define B 3\nB")
    assert [(d.code, d.span.line) for d in diags.errors] == [("SZ1006", 2)]
    assert [t.text for t in tokens[:-1]] == ["F", "(", "1", ",", "2", "3"]


# ------------------------------------------------------------------ # and ##
def test_stringising_spells_the_argument():
    tokens, _ = run('#define STR(x) #x\nSTR(a  +   "q\\"" b)')
    tok = tokens[0]
    assert tok.kind is TokenKind.STRING
    assert tok.text == '"a + \\"q\\\\\\"\\" b"'


def test_stringising_an_empty_argument_gives_an_empty_string():
    tokens, _ = run("#define STR(x) #x\nSTR()")
    assert (tokens[0].text, tokens[0].value) == ('""', "")


def test_pasting_makes_one_token_that_is_rescanned():
    assert out("#define CAT(a, b) a##b\n#define xy 7\nCAT(x, y) CAT(float, 4) CAT(1., 5f)") == "7 float4 1.5f"
    tokens, _ = run("#define CAT(a, b) a##b\nCAT(1., 5f)")
    assert (tokens[0].kind, tokens[0].value, tokens[0].suffix) == (TokenKind.FLOAT, 1.5, "f")


def test_pasting_with_an_empty_argument_keeps_the_other_side():
    assert out("#define CAT(a, b) a ## b\nCAT(, x) CAT(y, ) CAT(,)") == "x y"


def test_pasted_operands_are_not_expanded_first():
    assert out("#define A 1\n#define CAT(a, b) a##b\nCAT(A, 2)") == "A2"


def test_an_invalid_paste_is_an_error():
    assert errors("#define CAT(a, b) a##b\nCAT(+, /)") == [("SZ1013", 1, 19)]


def test_hash_without_a_parameter_is_an_error_in_the_definition():
    assert errors("#define F(x) #y\nF(1)") == [("SZ1007", 1, 14)]


def test_paste_at_the_ends_of_a_body_is_an_error():
    assert errors("#define F(x) ## x") == [("SZ1007", 1, 14)]


def test_malformed_parameter_lists_are_errors():
    assert [c for c, _, _ in errors("#define F(a b) a\n#define G(a, a) a\n#define H(1) 1\n#define")] == [
        "SZ1007", "SZ1007", "SZ1007", "SZ1007",
    ]  # fmt: skip


# ------------------------------------------------------------------ variadic macros
def test_variadic_arguments_fill_va_args():
    assert out("#define CALL(f, ...) f(__VA_ARGS__)\nCALL(g, 1, (2, 3)) CALL(h)") == "g ( 1 , ( 2 , 3 ) ) h ( )"


def test_gnu_comma_paste_drops_the_comma_with_no_variable_arguments():
    assert out("#define F(fmt, ...) p(fmt, ## __VA_ARGS__)\nF(a) F(a, b)") == "p ( a ) p ( a , b )"


# ------------------------------------------------------------------ __FILE__ and __LINE__
def test_line_and_file_builtins():
    tokens, _ = run("\n\nint l = __LINE__; string f = __FILE__;", name="dir/x.fx")
    assert (find(tokens, "3").kind, find(tokens, "3").value) == (TokenKind.INT, 3)
    assert any(t.kind is TokenKind.STRING and t.value == "dir/x.fx" for t in tokens)


def test_line_inside_a_macro_is_the_line_of_the_use():
    tokens, _ = run("#define HERE __LINE__\n\n\nHERE")
    assert tokens[0].value == 4


def test_only_file_and_line_are_predefined():
    assert out("#if defined(__FILE__) && defined(__LINE__) && !defined(SHADER_MODEL) && !defined(_WIN32)\nok\n#endif") == "ok"


# ------------------------------------------------------------------ conditionals
def test_if_else_chooses_one_group():
    text = "#if A == 2\ntwo\n#elif A == 3\nthree\n#else\nother\n#endif"
    assert out(text, defines={"A": "2"}) == "two"
    assert out(text, defines={"A": "3"}) == "three"
    assert out(text) == "other"


def test_ifdef_and_ifndef():
    assert out("#define X\n#ifdef X\na\n#endif\n#ifndef X\nb\n#endif\n#ifndef Y\nc\n#endif") == "a c"


def test_defined_in_both_spellings_and_its_operand_is_not_expanded():
    assert out("#define X Y\n#if defined X && defined(X) && !defined Y\nyes\n#endif") == "yes"


@pytest.mark.parametrize(
    ("expr", "value"),
    [
        ("1 + 2 * 3 == 7", True),
        ("(1 + 2) * 3 == 9", True),
        ("10 / 3 == 3 && 10 % 3 == 1", True),
        ("-7 / 2 == -3 && -7 % 2 == -1", True),  # C truncates toward zero
        ("1 << 4 == 16 && 256 >> 4 == 16", True),
        ("(6 & 3) == 2 && (6 | 3) == 7 && (6 ^ 3) == 5", True),
        ("~0 == -1 && !0 == 1 && !5 == 0", True),
        ("2 > 1 && 1 >= 1 && 1 < 2 && 2 <= 2 && 1 != 2", True),
        ("0 || 0", False),
        ("1 ? 0 : 1", False),
        ("0 ? 1 : 2 == 2", True),
        ("1 ? 2 ? 3 : 4 : 5 == 3", True),
        ("0x10 == 16 && 010 == 8 && 5u == 5", True),
        ("UNKNOWN_NAME", False),
        ("UNKNOWN_NAME == 0", True),
        ("-1 < 0", True),
    ],
)
def test_if_expressions(expr, value):
    assert out(f"#if {expr}\nyes\n#else\nno\n#endif") == ("yes" if value else "no")


def test_if_expressions_expand_macros():
    assert out("#define V 3\n#define TWICE(x) ((x) * 2)\n#if TWICE(V) == 6\nyes\n#endif") == "yes"


def test_nested_conditionals_in_a_skipped_group_are_skipped_whole():
    assert out("#if 0\n#if 1\na\n#else\nb\n#endif\nc\n#else\nd\n#endif") == "d"


def test_elif_after_a_taken_group_is_not_evaluated():
    assert out("#if 1\na\n#elif 1/0\nb\n#endif") == "a"


def test_skipped_groups_are_not_checked_for_errors():
    assert out("#if 0\nfloat $ ' @ \"open\n#bogus directive\n#define F(\n#include <nothere>\n#error no\n#endif\nok") == "ok"


def test_unterminated_comments_are_reported_even_in_skipped_groups():
    codes = [c for c, _, _ in errors("#if 0\n/* never closed\n#endif\n")]
    assert "X1004" in codes


def test_lexer_errors_in_live_text_are_reported():
    assert errors("float $a;") == [("X3000", 1, 7)]


def test_bad_if_expressions_are_errors_and_the_group_is_skipped():
    tokens, diags = run("#if 1 +\na\n#endif\n#if 1/0\nb\n#endif\n#if (1\nc\n#endif\n#if\nd\n#endif\n#if 1.5\ne\n#endif")
    assert [(d.code, d.span.line) for d in diags.errors] == [
        ("SZ1009", 1), ("SZ1009", 4), ("SZ1009", 7), ("SZ1009", 10), ("SZ1009", 13),
    ]  # fmt: skip
    assert tokens[0].kind is TokenKind.EOF


def test_stray_else_elif_and_endif_are_errors():
    assert errors("#endif\n#else\n#elif 1\nx") == [("SZ1002", 1, 1), ("SZ1002", 2, 1), ("SZ1002", 3, 1)]


def test_else_after_else_is_an_error():
    tokens, diags = run("#if 0\na\n#else\nb\n#else\nc\n#endif")
    assert [(d.code, d.span.line) for d in diags.errors] == [("SZ1004", 5)]
    assert [t.text for t in tokens[:-1]] == ["b"]


def test_an_unterminated_if_is_an_error_at_the_if():
    assert errors("a\n  #ifdef X\nb\n") == [("SZ1003", 2, 3)]


def test_ifdef_without_a_name_is_an_error():
    assert errors("#ifdef\nx\n#endif") == [("SZ1012", 1, 1)]


def test_extra_tokens_after_endif_warn():
    _, diags = run("#if 1\n#endif X\n")
    assert [(d.code, d.severity) for d in diags] == [("SZ1014", Severity.WARNING)]


# ------------------------------------------------------------------ #include
def test_include_quoted_is_relative_to_the_including_file():
    files = {"fx/common.fxh": "float common;", "fx/sub/inner.fxh": "#include \"../common.fxh\"\nfloat inner;"}
    assert out('#include "sub/inner.fxh"\nmain', files, name="fx/effect.fx") == "float common ; float inner ; main"


def test_include_quoted_falls_back_to_include_dirs_and_angled_uses_only_them():
    files = {"lib/a.fxh": "A", "lib/b.fxh": "B", "b.fxh": "local"}
    assert out('#include "a.fxh"\n#include <b.fxh>', files, include_dirs=["lib"]) == "A B"


def test_include_with_backslashes_works():
    assert out('#include "inc\\\\x.fxh"', {"inc/x.fxh": "X"}) == "X"


def test_include_through_a_macro():
    assert out('#define HDR "h.fxh"\n#include HDR', {"h.fxh": "H"}) == "H"


def test_included_tokens_point_into_the_included_file():
    tokens, _ = run('float a;\n#include "lib.fxh"\nfloat c;', {"lib.fxh": "\n  float b;"})
    b = find(tokens, "b")
    assert (b.span.file.name, b.span.line, b.span.column) == ("lib.fxh", 2, 9)
    assert b.span.file.text == "\n  float b;"
    assert find(tokens, "c").span.file.name == "main.fx"


def test_macros_defined_in_an_include_are_visible_after_it():
    assert out('#include "m.fxh"\nM', {"m.fxh": "#define M 7\n"}) == "7"


def test_a_missing_include_is_fxc_x1507_at_the_directive():
    tokens, diags = run('float a;\n  #include "nope.fxh"\nfloat b;')
    [err] = diags.errors
    assert (err.code, err.message, err.span.line, err.span.column) == (
        "X1507", "failed to open source file: 'nope.fxh'", 2, 3,
    )  # fmt: skip
    assert [t.text for t in tokens if t.kind is TokenKind.IDENT] == ["float", "a", "float", "b"]


def test_a_malformed_include_is_an_error():
    assert errors("#include nothing\n#include\n") == [("SZ1012", 1, 1), ("SZ1012", 2, 1)]


def test_an_include_cycle_is_a_diagnostic_not_a_recursion():
    files = {"a.fxh": '#include "b.fxh"\nfloat a;', "b.fxh": '#include "a.fxh"\nfloat b;'}
    tokens, diags = run('#include "a.fxh"', files)
    [err] = diags.errors
    assert (err.code, err.span.file.name, err.span.line) == ("SZ1010", "b.fxh", 1)
    assert [t.text for t in tokens if t.kind is TokenKind.IDENT] == ["float", "b", "float", "a"]


def test_a_guarded_cycle_is_not_an_error():
    files = {
        "a.fxh": '#ifndef A_H\n#define A_H\n#include "b.fxh"\nfloat a;\n#endif\n',
        "b.fxh": '#ifndef B_H\n#define B_H\n#include "a.fxh"\nfloat b;\n#endif\n',
    }
    assert out('#include "a.fxh"\n#include "b.fxh"\n#include "a.fxh"', files) == "float b ; float a ;"


def test_pragma_once_includes_a_file_once():
    assert out('#include "o.fxh"\n#include "o.fxh"', {"o.fxh": "#pragma once\nfloat o;"}) == "float o ;"


def test_an_unguarded_header_is_included_each_time():
    assert out('#include "u.fxh"\n#include "u.fxh"', {"u.fxh": "u"}) == "u u"


def test_a_header_with_an_else_branch_is_no_include_guard():
    files = {"g.fxh": "#ifndef G\n#define G\nfirst\n#else\nagain\n#endif\n"}
    assert out('#include "g.fxh"\n#include "g.fxh"', files) == "first again"


def test_include_depth_is_capped():
    files = {f"d{i}.fxh": f'#include "d{i + 1}.fxh"' for i in range(40)}
    codes = [c for c, _, _ in errors('#include "d0.fxh"', files)]
    assert codes == ["SZ1011"]


def test_the_default_reader_reads_utf8_with_a_bom_from_disk(tmp_path):
    (tmp_path / "inc.fxh").write_bytes("\ufeff#define FROM_DISK 1\n".encode())
    main = tmp_path / "main.fx"
    diags = Diagnostics()
    tokens = preprocess(SourceFile(str(main), '#include "inc.fxh"\nFROM_DISK'), diags)
    assert not diags.has_errors
    assert [t.text for t in tokens[:-1]] == ["1"]


def test_unterminated_if_in_an_include_is_reported_in_that_file():
    _, diags = run('#include "h.fxh"\n#endif', {"h.fxh": "#if 1\n"})
    assert [(d.code, d.span.file.name) for d in diags.errors] == [("SZ1003", "h.fxh"), ("SZ1002", "main.fx")]


# ------------------------------------------------------------------ spans through macros
def test_a_macro_token_points_into_the_body_and_back_to_the_use():
    tokens, _ = run("#define RED float4(1, 0, 0, 1)\n\nreturn   RED;")
    f4 = tokens[1]
    assert f4.text == "float4"
    assert (f4.span.line, f4.span.column) == (1, 13)
    use = f4.span.expanded_from
    assert (use.line, use.column, use.text) == (3, 10, "RED")


def test_arguments_keep_their_use_site_spans():
    tokens, _ = run("#define TWICE(x) (x + x)\nTWICE(  value )")
    values = [t for t in tokens if t.text == "value"]
    assert [(t.span.line, t.span.column, t.span.expanded_from) for t in values] == [(2, 9, None)] * 2
    plus = find(tokens, "+")
    assert (plus.span.line, plus.span.expanded_from.text) == (1, "TWICE")


def test_nested_expansions_chain_their_use_sites():
    tokens, _ = run("#define INNER 5\n#define OUTER (INNER)\nOUTER")
    five = find(tokens, "5")
    assert five.span.line == 1
    assert five.span.expanded_from.text == "INNER" and five.span.expanded_from.line == 2
    assert five.span.expanded_from.expanded_from.line == 3


def test_macros_from_an_include_point_into_the_include():
    tokens, _ = run('#include "m.fxh"\nONE', {"m.fxh": "\n#define ONE 1\n"})
    one = tokens[0]
    assert (one.span.file.name, one.span.line, one.span.column) == ("m.fxh", 2, 13)
    assert one.span.expanded_from.file.name == "main.fx"


def test_an_expansion_takes_the_spacing_of_the_use():
    tokens, _ = run("#define E  x\na(E)")
    assert [t.space_before for t in tokens[:-1]] == [False, False, False, False]


# ------------------------------------------------------------------ #line
def test_line_directive_renumbers_the_following_lines():
    tokens, diags = run('a\n#line 100 "other.fx"\nb\nc\n#error here')
    b, c = find(tokens, "b"), find(tokens, "c")
    assert (b.span.file.name, b.span.line, c.span.line) == ("other.fx", 100, 101)
    assert b.span.file.origin.name == "main.fx" and b.span.text == "b"
    assert find(tokens, "a").span.line == 1
    [err] = diags.errors
    assert (err.span.file.name, err.span.line) == ("other.fx", 102)


def test_line_without_a_name_keeps_the_file_name():
    tokens, _ = run("#line 10\nx __LINE__ __FILE__")
    assert [(t.span.file.name, t.span.line) for t in tokens[:1]] == [("main.fx", 10)]
    assert tokens[1].value == 10 and tokens[2].value == "main.fx"


def test_a_bad_line_directive_is_an_error():
    assert errors('#line x\n#line 3 four\n') == [("SZ1012", 1, 1), ("SZ1012", 2, 9)]


# ------------------------------------------------------------------ #pragma, #error, unknown
def test_pragmas_are_ignored_with_a_note():
    tokens, diags = run("#pragma pack_matrix(row_major)\n#pragma warning(disable : 3206)\nx")
    assert [(d.severity, d.code, d.span.line) for d in diags] == [
        (Severity.NOTE, "SZ1015", 1), (Severity.NOTE, "SZ1015", 2),
    ]  # fmt: skip
    assert "pack_matrix(row_major)" in list(diags)[0].message
    assert [t.text for t in tokens[:-1]] == ["x"]


def test_error_directive_reports_its_text():
    _, diags = run("\n#error Shader model 3 isn't supported here // why\n")
    [err] = diags.errors
    assert (err.code, err.span.line, err.span.column) == ("X1501", 2, 1)
    assert err.message == "#error Shader model 3 isn't supported here"


def test_an_unknown_directive_is_an_error_and_the_line_is_dropped():
    tokens, diags = run("#frobnicate x y\nz")
    assert [(d.code, d.span.line) for d in diags.errors] == [("SZ1001", 1)]
    assert "'#frobnicate'" in diags.errors[0].message
    assert [t.text for t in tokens[:-1]] == ["z"]


def test_the_null_directive_is_allowed():
    assert out("#\nx") == "x"


def test_a_shader_with_tags_and_macros_comes_through():
    text = (
        "/// <summary>Amount</summary>\n"
        "float Amount : register(C0);\n"
        "sampler2D input : register(S0);\n"
        "#define GRAY(c) dot((c).rgb, float3(0.3, 0.59, 0.11))\n"
        "float4 main(float2 uv : TEXCOORD) : COLOR {\n"
        "    float4 c = tex2D(input, uv);\n"
        "    return float4(lerp(c.rgb, GRAY(c), Amount), c.a);\n"
        "}\n"
    )
    result = out(text)
    assert "lerp ( c . rgb , dot ( ( c ) . rgb , float3 ( 0.3 , 0.59 , 0.11 ) ) , Amount )" in result


# ------------------------------------------------------------------ robustness
def test_a_guarded_header_is_not_read_again():
    reads: list[str] = []

    def read(path: Path) -> str:
        reads.append(path.as_posix())
        return "#ifndef H\n#define H\nh\n#endif\n"

    diags = Diagnostics()
    tokens = preprocess(SourceFile("m.fx", '#include "h.fxh"\n#include "h.fxh"'), diags, read_file=read)
    assert [t.text for t in tokens[:-1]] == ["h"]
    assert reads == ["h.fxh"]


def test_an_include_in_a_skipped_group_is_not_read():
    def read(path: Path) -> str:
        raise AssertionError(f"read {path}")

    diags = Diagnostics()
    preprocess(SourceFile("m.fx", '#if 0\n#include "x.fxh"\n#endif\n'), diags, read_file=read)
    assert len(diags) == 0


def test_a_bad_command_line_define_is_a_diagnostic():
    _, diags = run("x", defines={"+X": "2"})
    assert [(d.code, d.span.file.name) for d in diags.errors] == [("SZ1007", "<command-line>")]


@pytest.mark.parametrize("seed", range(4))
def test_random_directive_soup_never_raises_and_keeps_the_output_contract(seed):
    import random

    pieces = [
        "#define ", "#undef ", "#if ", "#ifdef ", "#elif ", "#else", "#endif", "#include ", "#line ",
        "#pragma ", "#error ", "#", "##", "A", "F", "(", ")", ",", "...", "__VA_ARGS__", "defined",
        "1", "0", '"a.fxh"', "<", ">", "\n", "\n", " ", "+", "/", "?", ":", "__LINE__", "x", "'", "\\\n", "/*",
    ]  # fmt: skip
    files = {"a.fxh": '#define A F(\nA 1)\n#include "a.fxh"\n'}
    rng = random.Random(seed)
    for _ in range(250):
        text = "".join(rng.choice(pieces) + rng.choice(("", " ")) for _ in range(rng.randint(1, 30)))
        tokens, _ = run(text, files)
        kinds = [t.kind for t in tokens]
        assert kinds[-1] is TokenKind.EOF and kinds.count(TokenKind.EOF) == 1, text
        assert TokenKind.NEWLINE not in kinds and TokenKind.HASH not in kinds, text
