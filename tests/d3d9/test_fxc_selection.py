"""Instruction selections fxc makes that this back end makes the same way (fxc's listings of the
same source, in the DirectX SDK and DXDecompiler corpora): each checked through the reader's
listing of the bytes, and rendered through the lifted bytecode against the HLSL's own render."""

from __future__ import annotations

import numpy as np
import pytest
from d3d9_helpers import picture
from shazzam.compiler.back.d3d9 import emit_d3d9
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.d3dbc import disassemble, read_shader
from shazzam.compiler.pipeline import BuildOptions, build_bytecode, build_effect
from shazzam.runtime import registers

SIZE = (16, 8)


def compiled(source: str, profile: str):
    """(the direct build, the emitted shader, the reader's instruction lines)."""
    b = build_effect(source, "Effect.fx", BuildOptions(profile=profile, languages=()))
    assert b.ok, [d.format() for d in b.diagnostics]
    diags = Diagnostics()
    shader = emit_d3d9(b.compilation.module, diags)
    assert shader is not None and shader.report.ok, [d.format() for d in diags]
    read = read_shader(shader.bytecode, "Effect.ps", Diagnostics())
    assert read is not None
    lines = [line.strip() for line in disassemble(read).splitlines()
             if line.startswith("    ") and not line.strip().startswith(("ps_", "def", "dcl"))]
    return b, shader, [line for line in lines if line]


def renders_the_same(renderer, b, shader, values: dict | None = None) -> None:
    """The lifted bytecode's render equals the HLSL's within 1/255 (same inputs, same values)."""
    lifted = build_bytecode(shader.bytecode, "Effect.ps", BuildOptions(languages=()))
    assert lifted.ok, [d.format() for d in lifted.diagnostics]
    inputs = {s.register: picture(*SIZE, seed=s.register + 1) for s in b.metadata.samplers}
    values = values or {}
    out = []
    for build in (b, lifted):
        effect = renderer.effect(build.glsl, build.metadata)
        names = {c.name for c in build.metadata.constants}
        for c in b.metadata.constants:
            if c.name in names:
                raw = values.get(c.name, c.default)
                effect.set(c.name, registers.components(c.property_name, c.dotnet_type, raw))
        for reg, image in inputs.items():
            effect.set_input(reg, image)
        out.append(effect.render(SIZE).astype(int))
    assert np.abs(out[0] - out[1]).max() <= 1


@pytest.mark.parametrize(("profile", "want"), [
    # ps_3_0: fxc's `mad oC0, v0.xxxy, c0.xyyx, c0.yyxy` (DXDecompiler's float4_construct2 test)
    ("ps_3_0", ["mad oC0, v0.xxxy, c0.xyyx, c0.yyxy"]),
    # ps_2_0 has no swizzle reading t0.x into x and t0.y into w: one mov, the mad takes the rest
    ("ps_2_0", ["mov r0.w, t0.y", "mad r0.xyz, t0.x, c0, c0.yzxw", "mov oC0, r0"]),
])
def test_a_vector_of_an_inputs_components_and_literals_is_a_mad_by_one_and_zero(renderer, profile, want):
    # float4(t.x, 0, 1, t.y): the literal lanes are the input times 0 plus the literal, no mov for them
    source = "float4 main(float2 t : TEXCOORD0) : COLOR\n{\n    return float4(t.x, 0, 1, t.y);\n}\n"
    b, shader, lines = compiled(source, profile)
    assert lines == want
    renders_the_same(renderer, b, shader)


def test_an_affine_function_of_an_input_and_literals_share_one_mad_in_ps_3_0(renderer):
    # float4(3 * t.xw - 1, 8, ...): fxc's `mad oC0.xyz, v0.xwxw, c0.xxyw, c0.zzww`
    source = ("float4 main(float4 t : TEXCOORD0) : COLOR\n{\n"
              "    return float4(3 * t.xw - 1, 8, abs(3 * t.x));\n}\n")
    b, shader, lines = compiled(source, "ps_3_0")
    assert "mad oC0.xyz, v0.xwxw" in "\n".join(lines)
    assert len(lines) == 3  # the mad, the product for abs, and its copy into oC0.w
    renders_the_same(renderer, b, shader)


def test_a_temporarys_components_and_literals_stay_movs():
    # 0 * inf is NaN: a computed value may be infinite, so its literal lanes are not multiplied by 0
    source = ("float4 main(float2 t : TEXCOORD0) : COLOR\n{\n"
              "    float2 q = 1 / t;\n    return float4(q.x, 0, 1, q.y) + q.x;\n}\n")
    _, _, lines = compiled(source, "ps_3_0")
    assert not any(line.startswith("mad") for line in lines)
    gathered = [line for line in lines if line.startswith("mov r1")]
    assert len(gathered) == 2  # the temporary's components, then the literal


@pytest.mark.parametrize("flag", [False, True])
def test_a_ps_2_0_bool_in_a_float_register_is_tested_negated_without_abs(renderer, flag):
    # a bool register holds 0 or 1: fxc's `cmp r0.xyz, -c0.x, v0, r0` (the DirectX SDK's
    # MeshFromOBJ), where -|b| would need an `abs` instruction in ps_2_0
    source = ("sampler2D input : register(s0);\nbool flag : register(c0);\n"
              "float4 main(float2 uv : TEXCOORD) : COLOR\n{\n    float4 c = tex2D(input, uv);\n"
              "    if (flag)\n        c.rgb *= uv.x;\n    return c;\n}\n")
    b, shader, lines = compiled(source, "ps_2_0")
    assert not any(line.startswith("abs") for line in lines)
    assert any(line.startswith("cmp") and ", -c0.x, " in line for line in lines), lines
    renders_the_same(renderer, b, shader, {"flag": flag})


_PS3_FLAG = ("sampler2D input : register(s0);\nbool flag : register(b0);\n"
             "float4 main(float2 uv : TEXCOORD) : COLOR\n{\n    float4 c = tex2D(input, uv);\n"
             "    if (flag)\n        c.rgb *= uv.x;\n{more}    return c;\n}}\n")


@pytest.mark.parametrize("flag", [False, True])
def test_a_ps_3_0_bool_register_read_once_as_a_value_chooses_by_a_static_if(renderer, flag):
    # `mov d, no / if b0 / mov d, yes / endif` (6 slots) instead of the 0/1 copy of b0 (if, mov,
    # else, mov, endif: 7) and a cmp on it (fxc itself puts such a bool in a float register)
    source = _PS3_FLAG.replace("{more}", "").replace("}}", "}")
    b, shader, lines = compiled(source, "ps_3_0")
    assert "else" not in lines and "if b0" in lines and "cmp" not in " ".join(lines)
    at = lines.index("if b0")
    assert lines[at + 1].startswith("mov ") and lines[at + 2] == "endif"  # (the mov before it: allocation's)
    renders_the_same(renderer, b, shader, {"flag": flag})


def test_a_ps_3_0_bool_register_read_twice_is_copied_once_as_0_or_1():
    source = _PS3_FLAG.replace("{more}", "    if (flag)\n        c.a *= uv.y;\n").replace("}}", "}")
    _, _, lines = compiled(source, "ps_3_0")
    assert lines[:5][0] == "if b0" and lines[2] == "else" and lines[4] == "endif"
    assert sum(line.startswith("cmp") for line in lines) >= 1


_LIGHT = ("float3 light : register(c0);\nfloat4 main(float3 p : TEXCOORD0, float3 n : TEXCOORD1) : COLOR\n{\n"
          "    float3 l = light - p;\n{body}\n}\n")


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
@pytest.mark.parametrize("body", [
    "    float k = saturate(dot(normalize(l), n));\n    return float4(k, k, k, 1) / dot(l, l);",
    "    float d2 = dot(l, l);\n    return float4(saturate(dot(normalize(l), n)) / d2, 0, 0, 1);",
])
def test_normalize_beside_dot_of_the_same_vector_shares_its_dp3(renderer, profile, body):
    # fxc's `dp3 r1.w, r1, r1 / rsq r0.x, r1.w / mul r1.xyz, r0.x, r1` beside the dot's other use
    # (the DirectX SDK's HDRCubeMap scene shader): 2 slots for the normalize, not nrm's 3;
    # the dot before the normalize or after it
    b, shader, lines = compiled(_LIGHT.replace("{body}", body), profile)
    ops = [line.split()[0] for line in lines]
    assert "nrm" not in ops and ops.count("dp3") == 1 and "rsq" in ops
    renders_the_same(renderer, b, shader, {"light": (0.3, 0.7, 0.2)})


def test_normalize_alone_stays_nrm():
    b, shader, lines = compiled(_LIGHT.replace("{body}", "    return float4(normalize(l), 1);"), "ps_2_0")
    assert [line.split()[0] for line in lines].count("nrm") == 1


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
def test_abs_is_a_source_modifier_in_ps_3_0_and_an_instruction_in_ps_2_0(renderer, profile):
    # ps_3_0 sources take _abs and -_abs (fxc's `mov oC0.x, -v0_abs.z` for -abs(t.z), DXDecompiler's
    # negate_absolute test); ps_2_0's take negation only, so abs is an instruction there
    source = ("float4 main(float4 t : TEXCOORD0) : COLOR\n{\n"
              "    float4 u = t * 2 - 1;\n    return float4(-abs(u.z), abs(u.x) * u.y, u.w, 1);\n}\n")
    b, shader, lines = compiled(source, profile)
    ops = [line.split()[0] for line in lines]
    text = "\n".join(lines)
    if profile == "ps_3_0":
        assert "abs" not in ops and "-r0_abs." in text and "_abs." in text.replace("-r0_abs.", "")
    else:
        assert "abs" in ops and "_abs" not in text
    renders_the_same(renderer, b, shader)


def test_an_inputs_components_beside_more_literals_than_one_register_holds_stay_movs():
    # 1 and 0 for the input's lanes plus three other literals: five values, no one def register
    source = "float4 main(float2 t : TEXCOORD0) : COLOR\n{\n    return float4(t.x, 0.25, 0.5, 0.75);\n}\n"
    _, _, lines = compiled(source, "ps_3_0")
    assert not any(line.startswith("mad") for line in lines) and len(lines) == 2
