from shazzam.compiler.diagnostics import Diagnostics, Severity
from shazzam.compiler.source import SourceFile
from shazzam.compiler.tags import (
    W_DUPLICATE_TAG,
    W_STRAY_CLOSING_TAG,
    W_UNCLOSED_TAG,
    W_UNKNOWN_TAG,
    read_tags,
)


def tags_of(text: str, name: str = "Effect.fx"):
    diags = Diagnostics()
    return read_tags(SourceFile(name, text), diags), list(diags)


def only_warning(diags):
    assert len(diags) == 1, [d.format() for d in diags]
    d = diags[0]
    assert d.severity is Severity.WARNING
    return d


def test_parameter_tags_come_from_the_block_right_above_the_declaration():
    ft, diags = tags_of(
        "/// <summary>How far</summary>\n"
        "/// <minValue>0.5</minValue>\n"
        "/// <maxValue>10</maxValue>\n"
        "/// <defaultValue>3.5</defaultValue>\n"
        "/// <type>Single</type>\n"
        "float Amount : register(c0);\n"
    )
    assert diags == []
    tags = ft.for_declaration(6)
    assert [(t.name, t.value) for t in tags.tags] == [
        ("summary", "How far"), ("minValue", "0.5"), ("maxValue", "10"), ("defaultValue", "3.5"), ("type", "Single"),
    ]  # fmt: skip
    assert tags.get("minValue").span.line == 2 and tags.get("minValue").span.column == 5


def test_blank_and_comment_lines_may_separate_a_block_from_its_declaration_as_in_shazzam():
    ft, _ = tags_of("/// <summary>A</summary>\n\n// note\nfloat a : register(c0);\nfloat b : register(c1);\n")
    assert ft.for_declaration(4).value("summary") == "A"
    assert ft.for_declaration(5).value("summary") is None  # code in between ends the association


def test_each_block_belongs_to_one_declaration():
    text = "/// <summary>A</summary>\nfloat a : register(c0);\n/// <summary>B</summary>\nfloat b : register(c1);\nfloat c;\n"
    ft, _ = tags_of(text)
    assert [ft.for_declaration(n).value("summary") for n in (2, 4, 5)] == ["A", "B", None]


def test_class_level_tags_are_read_from_the_file_header():
    ft, diags = tags_of(
        "/// <class>Swirly</class>\n/// <namespace>My.Effects</namespace>\n"
        "/// <description>Swirls &amp; twirls</description>\n/// <target>Silverlight</target>\n"
        "/// These are Shazzam tags; this line is just a comment.\n"
        "sampler2D input : register(s0);\n"
    )
    assert diags == []
    c = ft.class_tags
    assert (c.value("class"), c.value("namespace"), c.value("description"), c.value("target")) == (
        "Swirly", "My.Effects", "Swirls & twirls", "Silverlight",
    )  # fmt: skip
    assert ft.for_declaration(6).tags == ()  # class tags are not parameter tags


def test_a_tag_may_run_over_several_lines():
    ft, diags = tags_of("/// <summary>The number of blocks.\n///   (6,4) is 6 columns</summary>\nfloat2 g : register(c0);\n")
    assert diags == []
    assert ft.for_declaration(3).value("summary") == "The number of blocks. (6,4) is 6 columns"


def test_a_second_opening_tag_instead_of_a_closing_one_is_reported_at_the_tag():
    ft, diags = tags_of("/// <summary>x</summary>\n  ///  <minValue>0/<minValue>\nfloat a : register(c0);\n")
    d = only_warning(diags)
    assert d.code == W_UNCLOSED_TAG
    assert d.location() == ("Effect.fx", 2, 8)
    assert "</minValue>" in d.message and "'/<minValue>'" in d.message
    assert ft.for_declaration(3).get("minValue") is None  # ignored, so the default applies
    assert ft.for_declaration(3).value("summary") == "x"


def test_a_closing_tag_without_its_angle_bracket_is_unclosed():
    _, diags = tags_of("/// <minValue>0,0/minValue>\nfloat2 a : register(c0);\n")
    d = only_warning(diags)
    assert (d.code, d.location()) == (W_UNCLOSED_TAG, ("Effect.fx", 1, 5))
    assert "'/minValue>'" in d.message


def test_an_unknown_tag_is_reported_with_its_position_and_skipped():
    ft, diags = tags_of("/// <summary>s</summary>\n/// <maxLength>5</maxLength>\n/// <maxValue>2</maxValue>\nfloat a : register(c0);\n")
    d = only_warning(diags)
    assert (d.code, d.location()) == (W_UNKNOWN_TAG, ("Effect.fx", 2, 5))
    assert "<maxLength>" in d.message
    assert ft.for_declaration(4).value("maxValue") == "2"


def test_a_tag_in_the_wrong_case_gets_a_suggestion():
    _, diags = tags_of("/// <MinValue>1</MinValue>\nfloat a : register(c0);\n")
    assert "did you mean <minValue>?" in only_warning(diags).message


def test_an_unclosed_tag_at_the_end_of_a_block():
    _, diags = tags_of("/// <summary>never closed\nfloat a : register(c0);\n/// </summary>\n")
    assert [(d.code, d.location()[1:]) for d in diags] == [(W_UNCLOSED_TAG, (1, 5)), (W_STRAY_CLOSING_TAG, (3, 5))]


def test_mismatched_closing_tag():
    ft, diags = tags_of("/// <minValue>0</maxValue>\nfloat a : register(c0);\n")
    d = only_warning(diags)
    assert (d.code, d.location()) == (W_UNCLOSED_TAG, ("Effect.fx", 1, 5))
    assert ft.for_declaration(2).tags == ()


def test_a_repeated_tag_keeps_the_first():
    ft, diags = tags_of("/// <summary>one</summary>\n/// <summary>two</summary>\nfloat a : register(c0);\n")
    d = only_warning(diags)
    assert (d.code, d.location()) == (W_DUPLICATE_TAG, ("Effect.fx", 2, 5))
    assert ft.for_declaration(3).value("summary") == "one"


def test_entities_are_decoded_and_nothing_else_is_interpreted():
    ft, diags = tags_of('/// <summary>a &lt;b&gt; &amp; &quot;c&quot; &apos;d&apos; &#65;&#x42; &nbsp; &#0;</summary>\nfloat a;\n')
    assert diags == []
    assert ft.for_declaration(2).value("summary") == "a <b> & \"c\" 'd' AB &nbsp; &#0;"


def test_hostile_text_is_only_data():
    evil = '</b>*/ } public static void Evil(){} " \' <!-- #include "x" &#13;&#10;next line'
    ft, diags = tags_of(f"/// <summary>{evil}</summary>\nfloat a : register(c0);\n")
    assert diags == []  # everything up to </summary> is the value, markup or not
    value = ft.for_declaration(2).value("summary")
    assert value.startswith("</b>*/ } public static void Evil(){}")
    assert "\n" not in value and "\r" not in value  # decoded line breaks are white space


def test_plain_less_than_signs_and_empty_tags_are_fine():
    ft, diags = tags_of("/// a < b and 3<4\n/// <summary/>\nfloat a;\n")
    assert diags == []
    assert ft.for_declaration(3).value("summary") == ""


def test_crlf_files_give_the_same_positions():
    ft, diags = tags_of("/// <summary>x</summary>\r\n/// <maxLength>1</maxLength>\r\nfloat a;\r\n")
    assert only_warning(diags).location() == ("Effect.fx", 2, 5)
    assert ft.for_declaration(3).value("summary") == "x"
