"""The C# and VB wrappers: golden files, the book's Example 6-6 -> 6-7, options, and hostile input.

Set SHAZZAM_UPDATE_GOLDEN=1 to rewrite the golden files after an intended change (then review the diff).
"""

import os
import re
from dataclasses import replace
from pathlib import Path

import pytest
from bookshaders import book_path, extract_listings
from shazzam.compiler.back.csharp import generate_csharp
from shazzam.compiler.back.dotnet import DotNetOptions, UnsafeNameError
from shazzam.compiler.back.vb import generate_vb
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.effect import effect_metadata
from shazzam.compiler.metadata import ConstantInfo, EffectMetadata, SamplerInfo

GOLDEN = Path(__file__).parent / "golden"
GENERATORS = {"cs": generate_csharp, "vb": generate_vb}
DOC_PREFIX = {"cs": "///", "vb": "'''"}


def const(name, hlsl, dotnet, reg, default, summary="", kind="c"):
    n = len(default)
    return ConstantInfo(name, hlsl, kind, reg, 1, dotnet, (0.0,) * n, (1.0,) * n, default, summary)


def sample_metadata(target: str) -> EffectMetadata:
    constants = [
        const("amount", "float", "Double", 0, (0.5,), "How much: 0 is none & 1 is <all>"),
        const("Fine", "float", "Single", 1, (0.1,)),
        const("center", "float2", "Point", 2, (0.5, -0.25), "The centre"),
        const("gridSize", "float2", "Size", 3, (60.0, 40.0)),
        const("tint", "float4", "Color", 4, (1.0, 128 / 255, 0.0, 1.0), "Tint colour"),
        const("tiny", "float", "Double", 5, (1e-05,)),
    ]
    if target == "wpf":
        constants += [
            const("dir", "float2", "Vector", 6, (1.0, 0.0)),
            const("light", "float3", "Point3D", 7, (0.0, 0.5, 1.0)),
            const("normal", "float3", "Vector3D", 8, (0.0, 0.0, 1.0)),
            const("quad", "float4", "Point4D", 9, (1.0, 2.0, 3.0, 4.0)),
            const("count", "int", "Int32", 0, (3.0,), kind="i"),
            const("enabled", "bool", "Boolean", 1, (1.0,), kind="b"),
        ]
    return EffectMetadata(
        class_name="SampleEffect",
        namespace="Shazzam.Samples",
        description="Everything a wrapper can hold",
        target=target,
        profile="ps_3_0" if target == "wpf" else "ps_2_0",
        entry="main",
        source_file="Sample.fx",
        samplers=(SamplerInfo("input", 0, "sampler2D"), SamplerInfo("texture2", 1, "sampler2D", "The second picture")),
        constants=tuple(constants),
    )


@pytest.mark.parametrize("target", ["wpf", "silverlight"])
@pytest.mark.parametrize("lang", ["cs", "vb"])
def test_generated_code_matches_the_golden_file(lang, target):
    options = DotNetOptions(assembly="ShaderLib", folder="Effects")
    text = GENERATORS[lang](sample_metadata(target), options)
    golden = GOLDEN / f"sample_{target}.{lang}"
    if os.environ.get("SHAZZAM_UPDATE_GOLDEN"):
        golden.parent.mkdir(exist_ok=True)
        golden.write_text(text, encoding="utf-8", newline="\n")
    assert text == golden.read_text(encoding="utf-8")


@pytest.mark.parametrize("lang", ["cs", "vb"])
def test_output_is_byte_stable(lang):
    meta = sample_metadata("wpf")
    assert GENERATORS[lang](meta) == GENERATORS[lang](EffectMetadata.from_json(meta.to_json()))


_CS_DP = re.compile(
    r"public static readonly DependencyProperty (\w+)Property = DependencyProperty\.Register\(\"(\w+)\", "
    r"typeof\((\w+)\), typeof\((\w+)\), new UIPropertyMetadata\((.+?)[\s,\\]+PixelShaderConstantCallback\((\d+)\)\)\);"
)


def dependency_properties(csharp: str) -> set[tuple[str, ...]]:
    """(field, name, type, owner, default, register) of every constant's DependencyProperty.Register."""
    flat = " ".join(csharp.replace("\\\\", ",").split()).replace("( ", "(").replace(" )", ")")
    return {m.groups() for m in _CS_DP.finditer(flat)}


def test_the_books_example_6_6_gives_example_6_7_property_for_property():
    path = book_path()
    if not path.is_file():
        pytest.skip(f"the book is not at {path}")
    listings = {s.name: s.source for s in extract_listings(path.read_text(encoding="utf-8"))}
    hlsl = "sampler2D input : register(s0);\n" + listings["ch6_example_6_6"]
    hlsl += "float4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(input, uv) + MyPoint1.x + MyPoint2.x + MySize.x + MyVector.x; }\n"
    compilation = compile_hlsl(hlsl, "TypeTags.fx")
    assert compilation.ok, [d.format() for d in compilation.diagnostics]
    diags = Diagnostics()
    ours = dependency_properties(generate_csharp(effect_metadata(compilation, diags=diags)))
    assert list(diags) == []
    book = dependency_properties(listings["ch6_example_6_7"])
    assert len(book) == 4
    assert ours == book


def test_book_figure_6_8_shape_sampler_constant_constructor_and_wrappers():
    compilation = compile_hlsl(
        "sampler2D input : register(s0);\n/// <summary>Explain the purpose of this variable.</summary>\n"
        "/// <minValue>0.5</minValue>\n/// <maxValue>10</maxValue>\n/// <defaultValue>3.5</defaultValue>\n"
        "float SampleInputParam : register(C0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(input, uv) * SampleInputParam; }\n",
        "ColorModifier.fx",
    )
    meta = effect_metadata(compilation, diags=Diagnostics())
    cs = " ".join(generate_csharp(meta).split())
    assert 'ShaderEffect.RegisterPixelShaderSamplerProperty("Input", typeof(ColorModifierEffect), 0);' in cs
    assert (
        'DependencyProperty.Register("SampleInputParam", typeof(double), typeof(ColorModifierEffect), '
        "new UIPropertyMetadata(((double)(3.5D)), PixelShaderConstantCallback(0)));" in cs
    )
    assert "this.UpdateShaderValue(InputProperty); this.UpdateShaderValue(SampleInputParamProperty);" in cs
    assert "public double SampleInputParam { get { return ((double)(this.GetValue(SampleInputParamProperty))); }" in cs
    assert "/// <summary>Explain the purpose of this variable.</summary> public double SampleInputParam" in cs


def test_options_namespace_indent_and_pack_uri():
    meta = sample_metadata("wpf")
    cs = generate_csharp(meta, DotNetOptions(namespace="Other.Place", indent="\t", assembly="My.Lib", folder="/Shaders/Ps/"))
    assert "namespace Other.Place\n{\n\tusing System;\n" in cs
    assert 'new Uri("pack://application:,,,/My.Lib;component/Shaders/Ps/SampleEffect.ps", UriKind.Absolute)' in cs
    vb = generate_vb(meta, DotNetOptions(indent="  "))
    assert "Namespace Shazzam.Samples\n\n  ''' <summary>" in vb
    assert 'New Uri("pack://application:,,,/Shazzam.Samples;component/SampleEffect.ps", UriKind.Absolute)' in vb


def test_silverlight_gets_a_relative_uri_property_metadata_and_no_media3d():
    meta = sample_metadata("silverlight")
    for text in (generate_csharp(meta), generate_vb(meta)):
        assert "/Shazzam.Samples;component/SampleEffect.ps" in text and "UriKind.Relative" in text
        assert "PropertyMetadata(" in text and "UIPropertyMetadata" not in text
        assert "Media3D" not in text and "pack://" not in text
    with pytest.raises(UnsafeNameError, match="Silverlight has no"):
        generate_csharp(sample_metadata("wpf"), DotNetOptions(target="silverlight"))


def test_a_property_named_like_a_framework_type_makes_the_code_spell_the_type_in_full():
    meta = replace(sample_metadata("wpf"), constants=(const("uri", "float", "Double", 0, (0.0,)), const("color", "float4", "Color", 1, (0, 0, 0, 1))))
    cs, vb = generate_csharp(meta), generate_vb(meta)
    assert "new global::System.Uri(\"pack:" in cs and ", UriKind.Absolute)" in cs
    assert "New Global.System.Uri(" in vb
    assert "public Color Color" in cs and "Color.FromArgb(255, 0, 0, 0)" in cs  # `Color Color` is fine as it is


def test_keyword_property_names_are_escaped():
    meta = replace(sample_metadata("wpf"), constants=(const("step", "float", "Double", 0, (0.0,)),))
    assert "Public Property [Step]() As Double" in generate_vb(meta)
    assert "public double Step\n" in generate_csharp(meta)


@pytest.mark.parametrize(
    "change",
    [
        {"class_name": "Evil(){}"},
        {"class_name": "class"},
        {"class_name": "Point"},
        {"namespace": "My.System"},
        {"namespace": "A;B"},
        {"namespace": "A.Namespace"},
        {"constants": (const('x"); Evil(); //', "float", "Double", 0, (0.0,)),)},
        {"constants": (const("a", "float", "Double", 0, (float("nan"),)),)},
        {"constants": (const("pixelShader", "float", "Double", 0, (0.0,)),)},
        {"constants": (const("a", "float", "Decimal", 0, (0.0,)),)},
        {"constants": (const("a", "float2", "Size", 0, (-1.0, 0.0)),)},
        {"constants": (const("a", "float2", "Point", 0, (1.0,)),)},
        {"samplers": (SamplerInfo("in\nput", 0, "sampler2D"),)},
        {"samplers": (SamplerInfo("input", True, "sampler2D"),)},
        {"samplers": (SamplerInfo("input", 0, "sampler2D", summary=["not", "text"]),)},
        {"description": 42},
        {"class_name": 7},
    ],
)
@pytest.mark.parametrize("lang", ["cs", "vb"])
def test_metadata_that_cannot_be_written_safely_is_refused(lang, change):
    with pytest.raises(UnsafeNameError):
        GENERATORS[lang](replace(sample_metadata("wpf"), **change))


@pytest.mark.parametrize("options", [DotNetOptions(assembly='X");Evil();("'), DotNetOptions(folder="../up"), DotNetOptions(folder="a b"), DotNetOptions(indent="x")])
def test_options_that_would_escape_the_uri_string_are_refused(options):
    with pytest.raises(UnsafeNameError):
        generate_csharp(sample_metadata("wpf"), options)


EVIL = '</summary>\n*/ } EVIL1\n public static void Evil(){}\r\n"EVIL3\u2028End Class EVIL4\u2029\x85Sub X() EVIL5\u202e "quoted" \' REM'
MARKERS = ("EVIL", "Evil(")


def lines_carrying(text: str, needles: tuple[str, ...]) -> list[str]:
    return [ln for ln in text.splitlines() if any(n in ln for n in needles)]


@pytest.mark.parametrize("lang", ["cs", "vb"])
def test_hostile_metadata_text_stays_inside_doc_comments(lang):
    sampler = SamplerInfo("input", 0, "sampler2D", EVIL)
    meta = replace(sample_metadata("wpf"), description=EVIL, samplers=(sampler,), constants=(const("a", "float", "Double", 0, (0.0,), EVIL),))
    text = GENERATORS[lang](meta)
    # Only \n ends a line in the output: every other line terminator either language knows is gone.
    for ch in "\r\u2028\u2029\x85\x0b\x0c\u202e":
        assert ch not in text
    carrying = lines_carrying(text, MARKERS)
    assert len(carrying) == 3 * 5  # description, sampler and constant summaries: five lines each
    assert all(ln.lstrip().startswith(DOC_PREFIX[lang]) for ln in carrying)
    assert "&lt;/summary&gt;" in text and "</summary>\n" in text


@pytest.mark.parametrize("lang", ["cs", "vb"])
def test_hostile_tags_in_a_shader_file_stay_inside_doc_comments(lang):
    hostile = "&lt;/summary&gt;&#10;*/ } EVIL1&#13;&#10; public static void Evil(){} \" End Class EVIL2 &#x2028; Sub X() '"
    hlsl = (
        f"/// <description>{hostile}</description>\nsampler2D input : register(s0);\n"
        f"/// <summary>{hostile}</summary>\nfloat a : register(c0);\n"
        "float4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(input, uv) * a; }\n"
    )
    compilation = compile_hlsl(hlsl, "Hostile.fx")
    meta = effect_metadata(compilation, diags=Diagnostics())
    assert "Evil(){}" in meta.constants[0].summary
    text = GENERATORS[lang](meta)
    carrying = lines_carrying(text, MARKERS)
    assert len(carrying) == 2
    assert all(ln.lstrip().startswith(DOC_PREFIX[lang]) for ln in carrying)


def code_lines(text: str, comment: str) -> list[str]:
    return [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.strip().startswith(comment)]


@pytest.mark.parametrize("target", ["wpf", "silverlight"])
def test_csharp_is_well_formed(target):
    text = generate_csharp(sample_metadata(target))
    depth = 0
    for line in code_lines(text, "//"):
        assert line.count("(") == line.count(")") and line.count('"') % 2 == 0, line
        depth += line.count("{") - line.count("}")
        assert depth >= 0, line
        if line not in ("{", "}", "get", "set") and not line.startswith(("namespace ", "public class ", "public ")):
            assert line.endswith(";"), line
    assert depth == 0


@pytest.mark.parametrize("target", ["wpf", "silverlight"])
def test_vb_is_well_formed(target):
    text = generate_vb(sample_metadata(target))
    stack = []
    openers = {"Namespace": "End Namespace", "Public Class": "End Class", "Public Sub New": "End Sub",
               "Public Property": "End Property", "Get": "End Get", "Set(": "End Set"}  # fmt: skip
    for line in code_lines(text, "'"):
        assert line.count("(") == line.count(")") and line.count('"') % 2 == 0, line
        if line.startswith("End "):
            assert stack and stack.pop() == line, line
            continue
        opener = next((o for o in openers if line.startswith(o)), None)
        if opener and not line.startswith("Public Shared"):
            stack.append(openers[opener])
    assert stack == []


@pytest.mark.parametrize("lang", ["cs", "vb"])
def test_the_banner_names_the_shader_file_safely(lang):
    meta = replace(sample_metadata("wpf"), source_file='C:\\fx\\My Swirl.fx')
    assert "generated by shazzam-compile from My Swirl.fx." in GENERATORS[lang](meta)
    meta = replace(sample_metadata("wpf"), source_file='/tmp/x\n} Evil();\u2028".fx')
    text = GENERATORS[lang](meta)
    (line,) = lines_carrying(text, ("Evil",))
    assert line.startswith("//" if lang == "cs" else "'") and line.endswith('from x__ Evil_____.fx.')
