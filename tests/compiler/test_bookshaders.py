"""The book's complete shaders come out of its text intact, and each one preprocesses cleanly."""

from collections import Counter

import pytest
from bookshaders import (
    BOOK_ERRORS,
    BOOK_TAG_MISTAKES,
    BOOK_WARNINGS,
    BookShader,
    book_shaders,
    extract_listings,
    extract_shaders,
    is_complete_shader,
)
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.preprocess import preprocess
from shazzam.compiler.source import SourceFile

FENCE = "```"


def _listing(caption: str, *pieces: str, between: str = "\n") -> str:
    blocks = between.join(f"{FENCE}\n{p}\n{FENCE}\n" for p in pieces)
    return f"Some prose.\n\n{caption}\n\n{blocks}\nMore prose.\n"


SHADER = "sampler2D s : register(s0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{\n    return tex2D(s, uv);\n}"


def test_a_captioned_listing_with_an_entry_function_is_a_complete_shader():
    text = _listing("Example 3-7. A made-up pass-through", SHADER)
    [shader] = extract_shaders(text)
    assert shader == BookShader("ch3_example_3_7", 3, 6, SHADER + "\n")


def test_page_break_pieces_separated_by_a_figure_caption_are_joined():
    first, second = SHADER.split("float4")
    text = _listing("Example 5-2. Split by a page", first, "float4" + second, between="\nFigure 5-9. A picture\n\n")
    [shader] = extract_shaders(text)
    assert "sampler2D s" in shader.source and "return tex2D" in shader.source


def test_a_block_after_prose_is_not_joined_to_the_listing():
    text = _listing("Example 4-1. Declarations only", "float a;") + f"{FENCE}\n{SHADER}\n{FENCE}\n"
    assert extract_shaders(text) == []
    assert [x.source for x in extract_listings(text)] == ["float a;\n"]


def test_fragments_and_prototypes_are_not_complete_shaders():
    assert not is_complete_shader("float4 color = tex2D(input, uv);\nreturn color;")
    assert not is_complete_shader("float4 main(float2 uv : TEXCOORD) : COLOR")  # no body
    assert not is_complete_shader("float4 f(float2 uv) { return 0; }")  # no COLOR semantic
    assert is_complete_shader("float4 Main(float2 p : TEXCOORD0) : COLOR0 { return 1; }")


def test_a_label_between_caption_and_code_is_allowed():
    text = "Example 7-2. Labelled\n\n[C#]\n\n" + f"{FENCE}\n{SHADER}\n{FENCE}\n"
    assert [s.name for s in extract_shaders(text)] == ["ch7_example_7_2"]


def test_the_book_yields_its_complete_shaders_per_chapter():
    shaders = book_shaders()
    per_chapter = Counter(s.chapter for s in shaders)
    assert per_chapter == {1: 1, 2: 1, 4: 4, 6: 2, 7: 5, 8: 18}
    assert len({s.name for s in shaders}) == len(shaders)
    assert all(is_complete_shader(s.source) for s in shaders)


def test_listings_split_by_page_breaks_come_back_whole():
    shaders = {s.name: s for s in book_shaders()}
    # Example 8-12 starts with its declarations on one page and ends with main on the next.
    gloom = shaders["ch8_example_8_12"].source
    assert gloom.index("sampler2D") < gloom.index(" main(")
    assert gloom.count("register(") == 5


def test_every_known_book_mistake_names_an_extracted_shader():
    names = {s.name for s in book_shaders()}
    assert set(BOOK_ERRORS) | set(BOOK_WARNINGS) | set(BOOK_TAG_MISTAKES) <= names


def test_the_tag_mistakes_listed_are_in_the_text():
    shaders = {s.name: s.source for s in book_shaders()}
    for name in ("ch8_example_8_24", "ch8_example_8_28"):
        assert "0/<minValue>" in shaders[name]
    assert "<maxLength>" in shaders["ch8_example_8_29"]


def test_every_book_shader_preprocesses_without_errors():
    failures = []
    for shader in book_shaders():
        diags = Diagnostics()
        tokens = preprocess(SourceFile(f"{shader.name}.fx", shader.source), diags)
        failures += [d.format() for d in diags.errors]
        assert any(t.is_ident("main") for t in tokens), shader.name
    assert failures == []


def test_a_missing_book_skips_instead_of_failing(tmp_path):
    with pytest.raises(pytest.skip.Exception, match="the book is not at"):
        book_shaders(tmp_path / "repo")
