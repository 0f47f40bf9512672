"""Shaders on which this back end once wrote bytecode that Direct3D 9 and our own reader refuse,
found by comparing with fxc's listings of real shaders: each now emits a `.ps` the validator
passes, our reader reads back without an error, and (where it computes something) that renders
as the HLSL's own preview does."""

from __future__ import annotations

import numpy as np
import pytest
from d3d9_helpers import build, job, picture, preview
from shazzam.compiler import d3d9_bytecode as bc
from shazzam.compiler.back.d3d9 import E_INVALID_CODE, refusals
from shazzam.compiler.back.d3d9.validate import validate
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.d3dbc import disassemble, read_shader
from shazzam.compiler.pipeline import BuildOptions, build_bytecode

SIZE = (16, 8)
BOOL_SELECT = """sampler2D input : register(s0);
bool flag : register(b0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    return flag ? c : c.bgra * 0.5;
}
"""


def _read_back(data: bytes) -> None:
    diags = Diagnostics()
    assert read_shader(data, "Effect.ps", diags) is not None, [d.format() for d in diags]


def _lifted_render(renderer, data: bytes, values: dict, inputs: dict) -> np.ndarray:
    lifted = build_bytecode(data, "Effect.ps", BuildOptions(languages=()))
    assert lifted.ok, [d.format() for d in lifted.diagnostics]
    effect = renderer.effect(lifted.glsl, lifted.metadata)
    for name, value in values.items():
        effect.set(name, value)
    for reg, image in inputs.items():
        effect.set_input(reg, image)
    return effect.render(SIZE)


def _arithmetic_reads(data: bytes, kind: int) -> list[str]:
    """The mnemonics of the instructions other than flow control that read a register of `kind`."""
    diags = Diagnostics()
    shader = read_shader(data, "Effect.ps", diags)
    assert shader is not None
    return [bc.OPS[i.op].mnemonic for i in shader.instructions
            if not bc.OPS[i.op].flow and any(s.kind == kind for s in i.srcs)]


# cmp oC0, -b0_abs, c0, c1: what this back end once wrote for `flag ? a : b`
CMP_OF_B0 = bc.pack_tokens([
    bc.version_token("ps_3_0"),
    bc.instruction_token(bc.Op.CMP, 4), bc.destination_token(bc.RegType.COLOROUT, 0, 0xF, 0),
    bc.source_token(bc.RegType.CONSTBOOL, 0, (0, 0, 0, 0), bc.SourceModifier.ABSNEG),
    bc.source_token(bc.RegType.CONST, 0, (0, 1, 2, 3), 0),
    bc.source_token(bc.RegType.CONST, 1, (0, 1, 2, 3), 0), bc.END_TOKEN])


def test_the_validator_refuses_an_arithmetic_instruction_reading_a_bool_register():
    report = validate(CMP_OF_B0)
    assert any("b0 is read only by flow control" in p for p in report.problems), report.problems


# mov r1.x, c0.x; mov oC0, r1: r1's y, z and w are read but never written
READ_UNWRITTEN = bc.pack_tokens([
    bc.version_token("ps_3_0"),
    bc.instruction_token(bc.Op.MOV, 2), bc.destination_token(bc.RegType.TEMP, 1, 0x1, 0),
    bc.source_token(bc.RegType.CONST, 0, (0, 0, 0, 0), 0),
    bc.instruction_token(bc.Op.MOV, 2), bc.destination_token(bc.RegType.COLOROUT, 0, 0xF, 0),
    bc.source_token(bc.RegType.TEMP, 1, (0, 1, 2, 3), 0), bc.END_TOKEN])


def test_the_validator_refuses_a_read_of_temporary_components_never_written_and_counts_the_register():
    report = validate(READ_UNWRITTEN)
    assert report.problems == ["#1 mov: r1: reads a component never written before"]
    assert report.temporaries == 2  # r0 and r1: the highest temporary used, counted from r0


def test_the_validator_passes_a_read_of_a_temporary_written_before():
    written = READ_UNWRITTEN.replace(bc.destination_token(bc.RegType.TEMP, 1, 0x1, 0).to_bytes(4, "little"),
                                     bc.destination_token(bc.RegType.TEMP, 1, 0xF, 0).to_bytes(4, "little"))
    report = validate(written)
    assert report.ok, report.problems
    assert report.temporaries == 2


def test_bytes_the_validator_refuses_are_not_shipped_but_refused_with_the_problem():
    refused = refusals(validate(CMP_OF_B0), "ps_3_0")
    assert [code for code, _ in refused] == [E_INVALID_CODE]
    assert "b0 is read only by flow control" in refused[0][1] and "no .ps written" in refused[0][1]


def test_a_bool_uniform_read_as_a_value_in_ps_3_0_is_read_only_by_an_if():
    b, shader = build(BOOL_SELECT, "ps_3_0")
    _read_back(shader.bytecode)
    assert _arithmetic_reads(shader.bytecode, bc.RegType.CONSTBOOL) == []
    diags = Diagnostics()
    text = disassemble(read_shader(shader.bytecode, "Effect.ps", diags))
    # b0 unswizzled, as in fxc's listings; read once, it chooses by a static if with no else
    # (test_fxc_selection.py has the forms for one read and for two)
    assert "    if b0\n" in text


@pytest.mark.parametrize("flag", [True, False])
def test_a_bool_uniform_selection_renders_through_its_bytecode_as_the_preview(renderer, flag):
    b, shader = build(BOOL_SELECT, "ps_3_0")
    inputs = {0: picture(*SIZE)}
    want = preview(renderer, b, SIZE, inputs, {"flag": flag}).astype(int)
    got = _lifted_render(renderer, shader.bytecode, {"flag": flag}, inputs).astype(int)
    assert np.abs(got - want).max() <= 1


@pytest.mark.parametrize("flag", [True, False])
def test_a_bool_uniform_selection_renders_in_wined3d_as_the_preview(psrender, renderer, flag):
    b, shader = build(BOOL_SELECT, "ps_3_0")
    inputs = {0: picture(*SIZE)}
    out = psrender.render([job(b, shader, SIZE, inputs, {"flag": flag})])[0]
    assert not isinstance(out, str), out
    want = preview(renderer, b, SIZE, inputs, {"flag": flag})
    assert np.abs(out.astype(int) - want.astype(int)).max() <= 1


UNREAD_POSITION = """sampler2D image : register(s0);
struct Interp { float4 hPos : POSITION; float2 uv : TEXCOORD0; float4 tint : TEXCOORD1; };
float4 main(Interp interp) : COLOR
{
    return tex2D(image, interp.uv);
}
"""


def _declared(data: bytes) -> list[str]:
    diags = Diagnostics()
    shader = read_shader(data, "Effect.ps", diags)
    assert shader is not None, [d.format() for d in diags]
    return [bc.register_name(d.dst.kind, d.dst.number) for d in shader.instructions
            if d.op is bc.Op.DCL and d.dst.kind != bc.RegType.SAMPLER]


@pytest.mark.parametrize(("profile", "inputs"), [("ps_2_0", ["t0"]), ("ps_3_0", ["v0"])])
def test_only_the_inputs_the_code_reads_are_declared_and_ps_2_0_never_declares_vpos(profile, inputs):
    # tigr_upscale.hlsl's pixel shader: the vertex shader's POSITION in its input struct, unread
    # (the front end leaves it out with SZ0503); ps_2_0 has no vPos, so its dcl made the file invalid
    b, shader = build(UNREAD_POSITION, profile)
    assert _declared(shader.bytecode) == inputs


def test_ps_2_0_texture_reads_write_the_whole_register_even_where_only_xy_is_used():
    # HDRCubeMap.fx's HDRPixEnvMap2Tex: the peephole once retargeted the first texld into the
    # gathering register's .xy, and ps_2_0 texld writes .xyzw only
    source = """samplerCUBE a : register(s0);
samplerCUBE b : register(s1);
float k : register(c0);
float4 main(float3 t : TEXCOORD0) : COLOR
{
    return k * float4(texCUBE(a, t).xy, texCUBE(b, t).xy);
}
"""
    b, shader = build(source, "ps_2_0")
    _read_back(shader.bytecode)
    texlds = [line for line in shader.listing.splitlines() if line.startswith("texld")]
    assert len(texlds) == 2 and all(line.split()[1].endswith(",") and "." not in line.split()[1] for line in texlds)
