"""The class-level `<profile>` tag: it overrides the default profile the caller passes (the editor's
setting, `--profile`, `BuildOptions.profile`, `compile_hlsl(profile=...)`), before type checking."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from shazzam.compiler import cli as compile_cli
from shazzam.compiler.driver import compile_file, compile_hlsl
from shazzam.compiler.pipeline import BuildOptions, build_effect
from shazzam.runtime import cli as render_cli
from shazzam.runtime.images import load_image

# tex2Dlod exists in ps_3_0 only: the tag must be read before the checker runs.
LOD = """/// <class>Lod</class>
/// <description>Reads the input at mip level 0</description>
/// <profile>ps_3_0</profile>
sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR { return tex2Dlod(input, float4(uv, 0, 0)); }
"""
PLAIN = "float4 main(float2 uv : TEXCOORD) : COLOR { return float4(uv, 0, 1); }\n"
INT_REGISTER = "int n : register(i0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR { return n; }\n"


def with_profile(value: str, body: str = PLAIN) -> str:
    return f"/// <description>x</description>\n///   <profile>{value}</profile>\n{body}"


@pytest.mark.parametrize("default", ["ps_2_0", "ps_3_0"])
@pytest.mark.parametrize("tagged", ["ps_2_0", "ps_3_0"])
def test_the_tag_overrides_the_default_profile(default, tagged):
    c = compile_hlsl(with_profile(tagged), profile=default)
    assert c.ok and c.module.profile == tagged
    assert c.diagnostics == []


@pytest.mark.parametrize("default", ["ps_2_0", "ps_3_0"])
def test_without_a_tag_the_default_profile_is_used(default):
    assert compile_hlsl(PLAIN, profile=default).module.profile == default


def test_tex2dlod_compiles_under_the_default_ps_2_0_when_the_tag_says_ps_3_0():
    c = compile_hlsl(LOD)
    assert c.ok, [d.format() for d in c.diagnostics]
    assert c.module.profile == "ps_3_0"
    untagged = compile_hlsl(LOD.replace("/// <profile>ps_3_0</profile>\n", ""))
    assert [d.code for d in untagged.errors] == ["X4532"]


def test_a_ps_2_0_tag_applies_ps_2_0_rules_under_a_ps_3_0_default():
    assert compile_hlsl(INT_REGISTER, profile="ps_3_0").ok
    c = compile_hlsl(with_profile("ps_2_0", INT_REGISTER), profile="ps_3_0")
    assert c.errors and "ps_2_0" in c.errors[0].message


@pytest.mark.parametrize("value, hint", [("ps_4_0", "it takes ps_2_0 or ps_3_0"), ("PS_3_0", "did you mean ps_3_0?"), ("", "it takes")])
@pytest.mark.parametrize("default", ["ps_2_0", "ps_3_0"])
def test_a_bad_value_warns_at_the_tag_and_falls_back_to_the_default(value, hint, default):
    c = compile_hlsl(with_profile(value), "Bad.fx", profile=default)
    assert c.ok and c.module.profile == default
    (warning,) = c.warnings
    assert (warning.code, warning.span.line, warning.span.column) == ("SZ3005", 2, 7)
    assert warning.format().startswith(f"Bad.fx(2,7): warning SZ3005: <profile> '{value}' is no shader model ({hint}")
    assert f"compiling for {default}, the default" in warning.message


def test_a_self_closing_tag_is_an_empty_bad_value():
    c = compile_hlsl("/// <profile/>\n" + PLAIN, profile="ps_3_0")
    assert c.module.profile == "ps_3_0" and [(d.code, d.span.column) for d in c.warnings] == [("SZ3005", 5)]


def test_only_the_main_files_tag_counts(tmp_path):
    (tmp_path / "common.fxh").write_text("/// <profile>ps_3_0</profile>\nfloat k : register(c0);\n", encoding="utf-8")
    c = compile_hlsl('#include "common.fxh"\n' + PLAIN, profile="ps_2_0", include_dirs=[tmp_path])
    assert c.ok and c.module.profile == "ps_2_0"


def test_compile_file_honours_the_tag(tmp_path):
    path = tmp_path / "lod.fx"
    path.write_text(LOD, encoding="utf-8")
    c = compile_file(path)
    assert c.ok and c.module.profile == "ps_3_0"


def test_the_pipeline_metadata_and_wrappers_carry_the_effective_profile():
    build = build_effect(LOD, "Lod.fx", BuildOptions(profile="ps_2_0"))
    assert build.ok and build.diagnostics == []  # <profile> is a known tag: no SZ3001
    assert build.metadata.profile == "ps_3_0"
    assert json.loads(build.metadata.to_json())["profile"] == "ps_3_0"


def test_a_second_profile_tag_is_ignored_with_a_warning():
    text = "/// <profile>ps_3_0</profile>\n/// <profile>ps_2_0</profile>\n" + PLAIN
    build = build_effect(text, "Two.fx", BuildOptions(profile="ps_2_0"))
    assert build.metadata.profile == "ps_3_0"
    assert [(d.code, d.span.line) for d in build.diagnostics] == [("SZ3004", 2)]


def test_the_tags_read_for_the_profile_serve_the_metadata_with_their_warnings_once():
    text = ("/// <profile>ps_3_0</profile>\n/// <summery>typo</summery>\n"
            "/// <summary>How much</summary>\n/// <minValue>2</minValue>\nfloat Amount : register(c0);\n" + PLAIN)
    build = build_effect(text, "Reused.fx", BuildOptions(profile="ps_2_0"))
    assert build.compilation.tags is not None  # the driver's reading, which the metadata reused
    assert [(d.code, d.span.line) for d in build.diagnostics] == [("SZ3001", 2)]
    (amount,) = build.metadata.constants
    assert (amount.summary, amount.minimum) == ("How much", (2.0,))
    plain = build_effect(text.replace("/// <profile>ps_3_0</profile>\n", ""), "Plain.fx")
    assert plain.compilation.tags is None  # no <profile> or <entry>: the metadata reads the tags
    assert [(d.code, d.span.line) for d in plain.diagnostics] == [("SZ3001", 1)]


def test_silverlight_with_a_ps_3_0_tag_still_warns_at_the_target_tag():
    text = "/// <target>Silverlight</target>\n/// <profile>ps_3_0</profile>\n" + PLAIN
    build = build_effect(text, "Sl.fx", BuildOptions(profile="ps_2_0"))
    assert [(d.code, d.span.line) for d in build.diagnostics] == [("SZ3106", 1)]
    assert "ps_3_0" in build.diagnostics[0].message


def test_shazzam_compile_honours_the_tag_without_profile(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("SHAZZAM_FXC", raising=False)
    fx = tmp_path / "Lod.fx"
    fx.write_text(LOD, encoding="utf-8")
    assert compile_cli.main([str(fx), "--check", "--json"]) == 0
    (result,) = json.loads(capsys.readouterr().out)["results"]
    assert result["metadata"]["profile"] == "ps_3_0" and result["diagnostics"] == []


def test_shazzam_compile_runs_fxc_for_the_tags_profile(tmp_path, monkeypatch):
    fake = tmp_path / "fakefxc.py"
    fake.write_text("import sys\nargs = sys.argv[1:]\nopen(args[args.index('/Fo') + 1], 'w').write(' '.join(args[:2]))\n")
    monkeypatch.setenv("SHAZZAM_FXC", f"{sys.executable} {fake}")
    fx = tmp_path / "Lod.fx"
    fx.write_text(LOD, encoding="utf-8")
    assert compile_cli.main([str(fx), "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "Lod" / "Lod.ps").read_text() == "/T ps_3_0"


def test_shazzam_render_honours_the_tag_without_profile(tmp_path: Path):
    fx = tmp_path / "Lod.fx"
    fx.write_text(LOD, encoding="utf-8")
    out = tmp_path / "lod.png"
    assert render_cli.main([str(fx), "--size", "16x8", "--out", str(out)]) == 0
    pixels = load_image(out)
    assert pixels.shape == (8, 16, 4) and len(np.unique(pixels[..., 0])) == 2  # the checkerboard, read back
