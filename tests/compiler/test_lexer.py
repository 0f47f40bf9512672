"""The lexer's raw token stream: literals, comments, positions, directives' HASH, errors."""

import pytest
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.lexer import tokenize
from shazzam.compiler.front.tokens import Token, TokenKind
from shazzam.compiler.source import SourceFile


def lex(text: str) -> tuple[list[Token], Diagnostics]:
    diags = Diagnostics()
    return tokenize(SourceFile("t.fx", text), diags), diags


def significant(text: str) -> list[Token]:
    tokens, diags = lex(text)
    assert not diags.has_errors, [d.format() for d in diags]
    return [t for t in tokens if t.kind not in (TokenKind.NEWLINE, TokenKind.EOF)]


def single(text: str) -> Token:
    [tok] = significant(text)
    return tok


@pytest.mark.parametrize(
    ("text", "kind", "value", "suffix"),
    [
        ("1.0f", TokenKind.FLOAT, 1.0, "f"),
        (".5", TokenKind.FLOAT, 0.5, ""),
        ("5.", TokenKind.FLOAT, 5.0, ""),
        ("1e-3", TokenKind.FLOAT, 0.001, ""),
        ("2.5E+2", TokenKind.FLOAT, 250.0, ""),
        ("2h", TokenKind.FLOAT, 2.0, "h"),
        ("3F", TokenKind.FLOAT, 3.0, "f"),
        ("1.5L", TokenKind.FLOAT, 1.5, "l"),
        ("0x1F", TokenKind.INT, 31, ""),
        ("0XffU", TokenKind.INT, 255, "u"),
        ("5u", TokenKind.INT, 5, "u"),
        ("7ul", TokenKind.INT, 7, "ul"),
        ("42", TokenKind.INT, 42, ""),
        ("017", TokenKind.INT, 15, ""),
        ("0", TokenKind.INT, 0, ""),
    ],
)
def test_numeric_literals_have_kind_value_and_suffix(text, kind, value, suffix):
    tok = single(text)
    assert (tok.kind, tok.value, tok.suffix, tok.text) == (kind, value, suffix, text)


def test_a_hex_literal_keeps_f_as_a_digit():
    tok = single("0x1f")
    assert (tok.kind, tok.value) == (TokenKind.INT, 31)


def test_an_invalid_suffix_is_an_error_at_the_suffix():
    tokens, diags = lex("float x = 1.0q;")
    [err] = diags.errors
    assert (err.code, err.span.line, err.span.column) == ("X3000", 1, 14)
    assert "invalid suffix 'q'" in err.message
    assert [t.text for t in tokens if t.kind is TokenKind.FLOAT] == ["1.0q"]


def test_identifiers_and_keywords_are_all_identifiers():
    assert [(t.kind, t.text) for t in significant("float4 _x1 register")] == [
        (TokenKind.IDENT, "float4"),
        (TokenKind.IDENT, "_x1"),
        (TokenKind.IDENT, "register"),
    ]


def test_punctuators_are_matched_longest_first():
    assert [t.text for t in significant("a<<=b>>c&&d||e!=f...::##")] == [
        "a", "<<=", "b", ">>", "c", "&&", "d", "||", "e", "!=", "f", "...", "::", "##",
    ]  # fmt: skip


def test_a_member_access_dot_is_not_a_float():
    assert [(t.kind, t.text) for t in significant("uv.xy")] == [
        (TokenKind.IDENT, "uv"),
        (TokenKind.PUNCT, "."),
        (TokenKind.IDENT, "xy"),
    ]


def test_a_string_literal_value_is_its_unquoted_text():
    tok = single('"shader.fxh"')
    assert (tok.kind, tok.value, tok.text) == (TokenKind.STRING, "shader.fxh", '"shader.fxh"')


def test_line_comments_and_shazzam_tags_are_whitespace():
    toks = significant("/// <summary>Amount</summary>\nfloat a; // trailing\n// whole line\n")
    assert [t.text for t in toks] == ["float", "a", ";"]


def test_a_block_comment_keeps_the_lines_it_spans():
    tokens, _ = lex("a /* one\ntwo\nthree */ b")
    kinds = [t.kind for t in tokens]
    assert kinds.count(TokenKind.NEWLINE) == 2
    b = tokens[-2]
    assert (b.text, b.span.line, b.span.column, b.space_before) == ("b", 3, 10, True)


def test_tokens_know_their_line_and_column():
    toks = significant("float4 main()\n{\n\treturn 0;\n}")
    where = [(t.text, t.span.line, t.span.column) for t in toks]
    assert where[0] == ("float4", 1, 1)
    assert where[1] == ("main", 1, 8)
    assert ("return", 3, 2) in where
    assert where[-1] == ("}", 4, 1)


def test_spans_cover_exactly_the_token_text():
    for tok in significant("float2 x = 0x10 + 1.5e3h;"):
        assert tok.span.text == tok.text


def test_space_before_records_whitespace_and_comments():
    toks = significant("a(b /*c*/d)")
    assert [t.space_before for t in toks] == [False, False, False, True, False]


def test_a_hash_starts_a_directive_only_at_the_start_of_a_line():
    tokens, _ = lex("  #define A 1 # 2\nx #y\n")
    hashes = [(t.kind, t.span.line) for t in tokens if t.text == "#"]
    assert hashes == [(TokenKind.HASH, 1), (TokenKind.PUNCT, 1), (TokenKind.PUNCT, 2)]


def test_a_hash_after_a_comment_still_starts_a_directive():
    tokens, _ = lex("/* c */ #if 1\n")
    assert tokens[0].kind is TokenKind.HASH


def test_a_line_continuation_joins_lines_without_a_newline_token():
    tokens, _ = lex("#define A 1 + \\\n 2\nA")
    kinds = [t.kind for t in tokens]
    assert kinds.count(TokenKind.NEWLINE) == 1
    two = next(t for t in tokens if t.text == "2")
    assert (two.span.line, two.span.column) == (2, 2)


def test_newline_tokens_end_lines_and_eof_ends_the_stream():
    tokens, _ = lex("a\n\nb")
    assert [t.kind for t in tokens] == [
        TokenKind.IDENT, TokenKind.NEWLINE, TokenKind.NEWLINE, TokenKind.IDENT, TokenKind.EOF,
    ]  # fmt: skip
    assert tokens[-1].span.start == tokens[-1].span.end == 4


def test_crlf_and_a_bom_do_not_change_positions():
    tokens, diags = lex("\ufeffa\r\nb")
    assert not diags.has_errors
    b = tokens[2]
    assert (b.text, b.span.line, b.span.column) == ("b", 2, 1)


def test_a_stray_character_is_reported_with_its_position_and_skipped():
    tokens, diags = lex("float a;\nfloat $b;")
    [err] = diags.errors
    assert (err.code, err.span.line, err.span.column) == ("X3000", 2, 7)
    assert "'$'" in err.message
    assert [t.text for t in tokens if t.kind is TokenKind.IDENT] == ["float", "a", "float", "b"]


def test_a_non_printable_character_is_shown_by_code_point():
    _, diags = lex("a \x01 b")
    [err] = diags.errors
    assert "U+0001" in err.message


def test_an_unterminated_comment_is_an_error_at_its_start():
    tokens, diags = lex("a\n  /* never closed\nb")
    [err] = diags.errors
    assert (err.code, err.span.line, err.span.column) == ("X1004", 2, 3)
    assert [t.text for t in tokens if t.kind is TokenKind.IDENT] == ["a"]


def test_an_unterminated_string_is_an_error():
    _, diags = lex('#include "abc\nfloat x;')
    [err] = diags.errors
    assert (err.code, err.span.line, err.span.column) == ("X1003", 1, 10)


def test_character_literals_are_rejected():
    _, diags = lex("int c = 'a';")
    [err] = diags.errors
    assert err.code == "X3000" and "character literal" in err.message


@pytest.mark.parametrize("text", [
    "float a = 1;\nfloat b;\n", "a /* two\nlines */ b\n\n\nc", "x\n# define Y\ny", "'q'\n@ z /* open\n",
    "a /* two\nlines */ # b\n", "a /* one line */ # b\n",
])
def test_without_newlines_the_tokens_and_diagnostics_are_the_same_less_the_line_ends(text):
    source = SourceFile("t.fx", text)
    with_lines, without_lines = Diagnostics(), Diagnostics()
    full = tokenize(source, with_lines)
    bare = tokenize(source, without_lines, newlines=False)
    assert bare == [t for t in full if t.kind is not TokenKind.NEWLINE]
    assert list(without_lines) == list(with_lines)


@pytest.mark.parametrize("text", [
    "float a = 1;\nfloat b;\n", "#define X 1\nx\ny\n# if 0 /* two\nlines */\nz\n", "a\n#error it's\nb\nc\n",
    "a\nb @\nc\n#x\nd\n", "x /* two\nlines */ y\n#define Z /* a\nb */ w\nv\n", "#if 1\n", "#",
])
def test_directive_newlines_are_the_line_ends_of_directives_and_all_after_the_first_diagnostic(text):
    source = SourceFile("t.fx", text)
    with_lines, directive_lines = Diagnostics(), Diagnostics()
    full = tokenize(source, with_lines)
    kept = tokenize(source, directive_lines, newlines="directives")
    first_error = min((d.span.start for d in with_lines), default=len(text) + 1)
    expected = []
    in_directive = False
    for t in full:
        if t.kind is TokenKind.HASH:
            in_directive = True
        if t.kind is not TokenKind.NEWLINE or in_directive or t.span.start > first_error:
            expected.append(t)
        if t.kind is TokenKind.NEWLINE:
            in_directive = False
    assert kept == expected
    assert list(directive_lines) == list(with_lines)
