import pytest
from shazzam.compiler.metadata import DOTNET_COMPONENTS
from shazzam.compiler.values import WPF_COLORS, format_value, parse_user_value, parse_value


@pytest.mark.parametrize(
    ("text", "expected"),
    [("0.5", 0.5), ("-1e-3", -0.001), (".5", 0.5), ("3", 3.0), ("+2.", 2.0), (" 7.25 ", 7.25), ("1E2", 100.0)],
)
def test_numbers_parse_in_the_invariant_culture(text, expected):
    assert parse_value(text, "Double") == (expected,)
    assert parse_value(text, "Single") == (expected,)


@pytest.mark.parametrize("text", ["0,5", "abc", "", "1.2.3", "nan", "inf", "1e999", "0x10", "5%"])
def test_text_that_is_not_one_number_is_refused(text):
    with pytest.raises(ValueError):
        parse_value(text, "Double")


@pytest.mark.parametrize("text", ["60,40", "60 40", "60, 40", " 60 ,40 "])
def test_two_component_values_take_commas_or_spaces(text):
    for t in ("Point", "Size", "Vector"):
        assert parse_value(text, t) == (60.0, 40.0)


def test_three_and_four_component_values():
    assert parse_value("1,2,3", "Point3D") == (1.0, 2.0, 3.0)
    assert parse_value("-1 0.5 3", "Vector3D") == (-1.0, 0.5, 3.0)
    assert parse_value("1,2,3,4", "Point4D") == (1.0, 2.0, 3.0, 4.0)


@pytest.mark.parametrize(("text", "dotnet"), [("1", "Point"), ("1,2,3", "Point"), ("1,,2", "Point"), ("1,2", "Point3D"), ("1,2,3", "Point4D")])
def test_the_wrong_number_of_components_is_refused_with_the_expected_count(text, dotnet):
    with pytest.raises(ValueError, match=f"{DOTNET_COMPONENTS[dotnet]} numbers"):
        parse_value(text, dotnet)


def test_a_size_cannot_be_negative():
    with pytest.raises(ValueError, match="negative"):
        parse_value("-1,2", "Size")
    assert parse_value("-1,2", "Point") == (-1.0, 2.0)


def test_the_full_wpf_colors_table_is_known():
    assert len(WPF_COLORS) == 141
    assert parse_value("Black", "Color") == (0.0, 0.0, 0.0, 1.0)
    assert parse_value("Navy", "Color") == (0.0, 0.0, 128 / 255, 1.0)
    assert parse_value("Transparent", "Color") == (1.0, 1.0, 1.0, 0.0)
    assert parse_value("CornflowerBlue", "Color") == (100 / 255, 149 / 255, 237 / 255, 1.0)
    assert parse_value("YellowGreen", "Color") == (154 / 255, 205 / 255, 50 / 255, 1.0)


def test_colour_names_ignore_case_as_wpf_does():
    assert parse_value("cornflowerblue", "Color") == parse_value("CORNFLOWERBLUE", "Color") == parse_value("CornflowerBlue", "Color")


@pytest.mark.parametrize(
    ("text", "argb"),
    [
        ("#F80", (0xFF, 0xFF, 0x88, 0x00)),
        ("#8F80", (0x88, 0xFF, 0x88, 0x00)),
        ("#336699", (0xFF, 0x33, 0x66, 0x99)),
        ("#80336699", (0x80, 0x33, 0x66, 0x99)),
        ("#80aabbcc", (0x80, 0xAA, 0xBB, 0xCC)),
    ],
)
def test_hex_colours_in_every_length(text, argb):
    a, r, g, b = argb
    assert parse_value(text, "Color") == (r / 255, g / 255, b / 255, a / 255)


def test_scrgb_colours_are_converted_to_srgb_bytes():
    # Linear 0.5 is sRGB byte 188 (0xBC); 1 and 0 stay at the ends; the alpha is linear already.
    assert parse_value("sc#1,0.5,1,0", "Color") == (188 / 255, 1.0, 0.0, 1.0)
    assert parse_value("sc#0.5, 0, 0, 0", "Color") == (0.0, 0.0, 0.0, 128 / 255)
    assert parse_value("sc#1,0.5,0.5", "Color") == (1.0, 188 / 255, 188 / 255, 1.0)  # no alpha: opaque


@pytest.mark.parametrize("text", ["#12345", "#GGHHII", "Bleu", "sc#1,2", "sc#a,b,c,d", "rgb(1,2,3)", ""])
def test_text_that_is_no_colour_is_refused(text):
    with pytest.raises(ValueError, match="colour"):
        parse_value(text, "Color")


def test_int32_and_boolean():
    assert parse_value("-3", "Int32") == (-3.0,)
    assert parse_value("2147483647", "Int32") == (2147483647.0,)
    for bad in ("3.5", "2147483648", "x"):
        with pytest.raises(ValueError):
            parse_value(bad, "Int32")
    assert [parse_value(t, "Boolean") for t in ("true", "False", "1", "0")] == [(1.0,), (0.0,), (1.0,), (0.0,)]
    with pytest.raises(ValueError, match="Boolean"):
        parse_value("yes", "Boolean")


def test_an_unknown_dotnet_type_is_an_error():
    with pytest.raises(ValueError, match="unknown .NET type"):
        parse_value("1", "Decimal")


@pytest.mark.parametrize(
    ("value", "dotnet", "text"),
    [
        ((0.5,), "Double", "0.5"),
        ((3.0,), "Double", "3"),
        ((-1e-05,), "Single", "-1e-05"),
        ((60.0, 40.0), "Point", "60,40"),
        ((1.0, 2.5, 3.0), "Point3D", "1,2.5,3"),
        ((0.2, 0.4, 0.6, 1.0), "Color", "#FF336699"),
        ((0.0, 0.0, 0.0, 0.0), "Color", "#00000000"),
        ((7.0,), "Int32", "7"),
        ((1.0,), "Boolean", "true"),
    ],
)
def test_format_value_writes_what_parse_value_reads_back(value, dotnet, text):
    assert format_value(value, dotnet) == text
    back = parse_value(text, dotnet)
    assert format_value(back, dotnet) == text
    if dotnet != "Color":
        assert back == value


def test_every_colour_name_round_trips_through_hex():
    for name in WPF_COLORS:
        value = parse_value(name, "Color")
        assert parse_value(format_value(value, "Color"), "Color") == value


def test_user_values_also_take_shader_unit_numbers_for_colours():
    assert parse_user_value("0.2,0.4,0.6,1", "Color") == (0.2, 0.4, 0.6, 1.0)
    assert parse_user_value("0.2 0.4 0.6", "Color") == (0.2, 0.4, 0.6, 1.0)
    assert parse_user_value("Red", "Color") == (1.0, 0.0, 0.0, 1.0)
    assert parse_user_value("0.25,0.75", "Point") == (0.25, 0.75)
    with pytest.raises(ValueError, match="0..1"):
        parse_user_value("2,0,0,1", "Color")
    with pytest.raises(ValueError):
        parse_user_value("0.2,0.4", "Color")
