"""Property-based tests (Hypothesis) of the stages that read raw user text: the lexer, the
preprocessor, Shazzam's value formats and tags. For any text: no exception escapes (only the
documented ValueError of the value parsers), every token and diagnostic span lies inside its file,
and the round trips hold (a token's text is the source text at its span; format_value reads back)."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.lexer import tokenize
from shazzam.compiler.front.preprocess import preprocess
from shazzam.compiler.front.tokens import TokenKind
from shazzam.compiler.metadata import DOTNET_COMPONENTS
from shazzam.compiler.source import SourceFile
from shazzam.compiler.tags import decode_entities, read_tags
from shazzam.compiler.values import format_value, parse_user_value, parse_value

SETTINGS = settings(max_examples=200, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])

# Text that looks like HLSL often enough to reach deep into the stages: fragments of the language
# (directives, macros, literals, comments, tags) mixed with arbitrary characters.
FRAGMENTS = ["#define ", "#if ", "#ifdef ", "#else\n", "#endif\n", "#include \"x.fxh\"\n", "#line 3 \"a\"\n",
             "#undef ", "#error ", "#pragma ", "defined(", "##", "#", "A", "B(x)", "(", ")", ",", "x", "1",
             "0x1F", "077", "1.5e3f", "2h", ".5", "1e", "\"s\"", "'c'", "//c\n", "/*", "*/", "\\\n", "\n", " ",
             "\t", "\r", "\0", "\ufeff", "é", "float4", "main", "return", ";", "{", "}", "///<summary>x</summary>\n",
             "9" * 30, "1" * 5000]  # fmt: skip
HLSLISH = st.lists(st.one_of(st.sampled_from(FRAGMENTS), st.text(max_size=5)), max_size=60).map("".join)


def _inside(span, file_text_length: int) -> bool:
    return 0 <= span.start <= span.end <= file_text_length


@SETTINGS
@given(HLSLISH)
def test_the_lexer_never_raises_and_its_tokens_are_the_text_at_their_spans(text):
    source = SourceFile("E.fx", text)
    diags = Diagnostics()
    tokens = tokenize(source, diags)
    assert tokens[-1].kind is TokenKind.EOF
    for t in tokens:
        assert _inside(t.span, len(source.text))
        if t.kind is not TokenKind.EOF:
            assert source.text[t.span.start : t.span.end] == t.text
    for d in diags:
        assert d.span is not None and _inside(d.span, len(source.text))


@SETTINGS
@given(HLSLISH)
def test_the_preprocessor_never_raises_and_every_span_lies_in_its_file(text):
    source = SourceFile("E.fx", text)
    diags = Diagnostics()
    tokens = preprocess(source, diags, read_file=lambda path: "#define FROM_INCLUDE 1\n")
    assert tokens and tokens[-1].kind is TokenKind.EOF
    assert not any(t.kind in (TokenKind.NEWLINE, TokenKind.HASH, TokenKind.EOF) for t in tokens[:-1])  # parse(preprocessed=True)
    for item in [t.span for t in tokens] + [d.span for d in diags]:
        assert item is not None and _inside(item, len(item.file.text))


TYPES = sorted(DOTNET_COMPONENTS)
NUMBERISH = st.lists(st.sampled_from(["1", "-", "+", ".", "5", "e", "E", "9" * 400, ",", " ", "#", "F", "sc#",
                                      "nan", "inf", "Red", "true", "0x"]), max_size=12).map("".join)  # fmt: skip


@SETTINGS
@given(st.one_of(st.text(max_size=30), NUMBERISH), st.sampled_from(TYPES))
def test_value_parsers_accept_or_raise_value_error_only(text, dotnet_type):
    for parse in (parse_value, parse_user_value):
        try:
            value = parse(text, dotnet_type)
        except ValueError:
            continue
        assert len(value) == DOTNET_COMPONENTS[dotnet_type] and all(math.isfinite(v) for v in value)


@SETTINGS
@given(st.sampled_from([t for t in TYPES if t not in ("Color", "Boolean", "Int32")]), st.data())
def test_formatted_values_read_back_exactly(dotnet_type, data):
    n = DOTNET_COMPONENTS[dotnet_type]
    low = 0.0 if dotnet_type == "Size" else -1e300
    value = tuple(data.draw(st.floats(min_value=low, max_value=1e300, allow_nan=False)) for _ in range(n))
    assert parse_value(format_value(value, dotnet_type), dotnet_type) == value


@SETTINGS
@given(st.integers(-(2**31), 2**31 - 1), st.booleans(), st.tuples(*[st.integers(0, 255)] * 4))
def test_integers_booleans_and_colours_read_back(n, b, argb):
    assert parse_value(format_value((float(n),), "Int32"), "Int32") == (float(n),)
    assert parse_value(format_value((float(b),), "Boolean"), "Boolean") == (float(b),)
    colour = tuple(c / 255 for c in argb)
    assert parse_value(format_value(colour, "Color"), "Color") == colour


TAGGY = st.lists(st.sampled_from(["/// ", "<", ">", "</", "summary", "minValue", "defaultValue", "class",
                                  "profile", "x", "&amp;", "&#" + "9" * 50 + ";", "&#x110000;", "&#0;", "\n",
                                  "float k : register(c0);\n", "]]>", "\"", "1.5"]), max_size=40).map("".join)  # fmt: skip


@SETTINGS
@given(st.one_of(TAGGY, st.text(max_size=40)))
def test_tags_never_raise_and_their_spans_lie_in_the_file(text):
    source = SourceFile("E.fx", text)
    diags = Diagnostics()
    tags = read_tags(source, diags)
    for tag in [*tags.class_tags.tags, *(t for block in tags.blocks.values() for t in block.tags)]:
        assert _inside(tag.span, len(source.text))
    for d in diags:
        assert d.span is not None and _inside(d.span, len(source.text))
    decode_entities(text)


SIMPLE_LINES = st.lists(st.one_of(
    st.tuples(st.sampled_from(["summary", "minValue", "maxValue", "defaultValue", "type", "class", "description",
                               "Summary", "unknown", "summary x"]),
              st.text(st.characters(blacklist_characters="<&\n\r"), max_size=12),
              st.sampled_from(["", " ", "\t", "  "]), st.sampled_from(["", " ", " x"]))
    .map(lambda t: f"/// {t[2]}<{t[0]}>{t[1]}</{t[0].split()[0]}>{t[3]}"),
    st.sampled_from(["///", "/// plain words", "/// a < b", "/// <summary>", "/// </summary>", "/// &amp;"]),
), min_size=1, max_size=5).map(lambda lines: "\n".join(lines) + "\nfloat k : register(c0);\n")


@SETTINGS
@given(SIMPLE_LINES)
def test_a_block_read_line_by_line_gives_what_the_whole_block_reading_gives(text):
    # the fast path for blocks of one complete plain tag a line (most) against the general reading
    from shazzam.compiler.tags import _doc_blocks, _parse_block, _simple_block

    source = SourceFile("E.fx", text)
    for _, lines in _doc_blocks(source):
        fast = _simple_block(source, lines)
        if fast is not None:
            diags = Diagnostics()
            assert fast == _parse_block(source, lines, diags)
            assert not list(diags)
