"""What the D3D9 back end writes, checked by hand and against fxc's errors: the book's
pass-through shader byte for byte (the instruction choice is forced there), the parts of the
token stream fxc writes (CTAB, def, dcl, masks, swizzles, modifiers), and fxc's wording for
shaders past the profile's limits."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from d3d9_helpers import build
from shazzam.compiler import d3d9_bytecode as bc
from shazzam.compiler.back.d3d9 import emit_d3d9
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front.d3dbc import disassemble, read_shader
from shazzam.compiler.pipeline import BuildOptions, build_effect

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "compiler"))
from test_d3dbc_disasm import CREATOR, PASS_THROUGH  # noqa: E402  (the book's listing, as fxc's tokens)

BOOK_PASS_THROUGH = """sampler2D ourImage : register(s0);
float4 main(float2 locationInSource : TEXCOORD) : COLOR
{
    return tex2D(ourImage, locationInSource.xy);
}
"""


def emitted(source: str, profile: str = "ps_2_0", creator: str | None = None):
    b = build_effect(source, "Effect.fx", BuildOptions(profile=profile, languages=()))
    assert b.ok, [d.format() for d in b.diagnostics]
    diags = Diagnostics()
    shader = emit_d3d9(b.compilation.module, diags, **({"creator": creator} if creator else {}))
    return shader, [d.format() for d in diags]


def listing_of(data: bytes) -> str:
    diags = Diagnostics()
    shader = read_shader(data, "Effect.ps", diags)
    assert shader is not None, [d.format() for d in diags]
    return disassemble(shader)


def test_the_books_pass_through_shader_is_fxcs_bytes_exactly():
    shader, errors = emitted(BOOK_PASS_THROUGH, creator=CREATOR)
    assert shader is not None, errors
    assert bc.unpack_tokens(shader.bytecode) == PASS_THROUGH


def test_ps_3_0_declares_its_texture_coordinate_as_v0_with_dcl_texcoord():
    shader, errors = emitted(BOOK_PASS_THROUGH, "ps_3_0")
    assert shader is not None, errors
    text = listing_of(shader.bytecode)
    # the texld writes oC0 itself, as in fxc's listing of the same shader (DXDecompiler's tex2d test)
    assert "    ps_3_0\n    dcl_texcoord v0.xy\n    dcl_2d s0\n    texld oC0, v0, s0\n\n" in text


def test_literals_become_defs_and_the_ctab_names_the_parameters_fxc_sorts_them():
    source = """sampler2D input : register(s0);
float Zeta : register(c1);
float Amount : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    return saturate(c * Amount * 2.5 + Zeta);
}
"""
    shader, errors = emitted(source)
    assert shader is not None, errors
    text = listing_of(shader.bytecode)
    params = text.split("// Parameters:")[1].split("// Registers:")[0]
    assert params.index("float Amount;") < params.index("float Zeta;") < params.index("sampler2D input;")
    assert "    def c2, 2.5," in text
    assert "_sat " in text  # saturate() is a result modifier, not an instruction


def test_write_masks_swizzles_and_negation_are_the_sources():
    source = """sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    return float4(c.bgr - c.a, c.a);
}
"""
    shader, errors = emitted(source, "ps_3_0")
    assert shader is not None, errors
    text = listing_of(shader.bytecode)
    assert "add oC0.xyz, -r0.w, r0.zyxw" in text or "add oC0.xyz, r0.zyxw, -r0.w" in text, text
    assert "mov oC0.w, r0.w" in text


@pytest.mark.parametrize(("profile", "tail"), [
    ("ps_3_0", ["texld r0, v0, s0", "mul oC0.xyz, r0, c0.x", "mov oC0.w, r0.w"]),
    ("ps_2_0", ["texld r0, t0, s0", "mul r0.xyz, r0, c0.x", "mov oC0, r0"]),
])
def test_ps_3_0_computes_the_colour_into_oc0_piece_by_piece_and_ps_2_0_copies_it_whole(profile, tail):
    # fxc's ps_3_0 listings write oC0 from the instructions that compute it, with partial masks;
    # ps_2_0 writes oC# only with a mov of a whole register
    source = """sampler2D input : register(s0);
float Amount : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    return float4(c.rgb * Amount, c.a);
}
"""
    shader, errors = emitted(source, profile)
    assert shader is not None, errors
    assert shader.listing.splitlines()[-3:] == tail, shader.listing


LONG = """sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    for (int i = 0; i < 12; i++)
        c = sin(c * 1.1 + 0.1);
    return c;
}
"""


def test_past_64_arithmetic_slots_ps_2_0_fails_with_fxcs_x5608_and_ps_3_0_fits():
    shader, errors = emitted(LONG)
    assert shader is None and len(errors) == 1
    assert "error X5608: compiled shader code uses too many arithmetic instruction slots (" in errors[0]
    assert errors[0].endswith("). Max. allowed by the target (ps_2_0) is 64")
    shader, errors = emitted(LONG, "ps_3_0")
    assert shader is not None and shader.arithmetic > 64, errors


def test_past_32_texture_slots_ps_2_0_fails_with_fxcs_x5609():
    taps = "\n".join(f"    s += tex2D(input, uv + float2({k} * 0.01, 0));" for k in range(34))
    source = f"sampler2D input : register(s0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{{\n    float4 s = 0;\n{taps}\n    return s;\n}}\n"
    shader, errors = emitted(source)
    assert shader is None
    assert any("error X5609: compiled shader code uses too many texture instruction slots (34). Max. allowed by "
               "the target (ps_2_0) is 32" in e for e in errors), errors


def test_a_fifth_level_of_dependent_reads_fails_in_ps_2_0_with_x5426():
    chain = "\n".join("    c = tex2D(input, c.xy);" for _ in range(4))
    source = f"sampler2D input : register(s0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{{\n    float4 c = tex2D(input, uv);\n{chain}\n    return c;\n}}\n"
    shader, errors = emitted(source)
    assert shader is None and len(errors) == 1 and "error X5426: " in errors[0], errors
    fewer = source.replace(chain, "\n".join(chain.splitlines()[:3]))
    shader, errors = emitted(fewer)
    assert shader is not None and shader.report.dependent_order == 3, errors


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
def test_the_validator_accepts_every_emitted_grayscale(profile):
    source = (Path(__file__).resolve().parents[2] / "samples" / "colour" / "GrayscaleRec601.fx").read_text()
    _, shader = build(source, profile)
    assert shader.report.ok and shader.temporaries <= (12 if profile == "ps_2_0" else 32)


def test_a_build_with_bytecode_reports_the_real_counts_in_place_of_the_estimate():
    source = (Path(__file__).resolve().parents[2] / "samples" / "blur" / "BoxBlur.fx").read_text()
    estimated = build_effect(source, "BoxBlur.fx", BuildOptions(languages=()))
    real = build_effect(source, "BoxBlur.fx", BuildOptions(languages=(), bytecode=True))
    assert real.ok and real.bytecode is not None and real.d3d9 is not None
    slots = real.compilation.slots
    assert (slots.arithmetic, slots.texture, slots.temporaries) == \
        (real.d3d9.arithmetic, real.d3d9.texture, real.d3d9.temporaries)
    assert slots.dependent_depth == real.d3d9.report.dependent_order + 1
    assert 1 <= real.d3d9.report.dependent_order <= 3  # computed coordinates, within ps_2_0's third order
    assert estimated.compilation.slots.texture == slots.texture == 16


def _heavy_ps2(trips):
    return ("sampler2D input : register(s0);\nfloat amount : register(c0);\n"
            "float4 main(float2 uv : TEXCOORD) : COLOR {\n    float4 c = tex2D(input, uv);\n"
            f"    for (int i = 0; i < {trips}; i++) {{ c.rgb += sin(c.gbr * amount + i) * 0.01; c.a = cos(c.r * i); }}\n"
            "    return c;\n}\n")


EXECUTES_PAST_65535 = """/// <profile>ps_3_0</profile>
sampler2D input : register(s0);
float amount : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR {
    float4 c = tex2D(input, uv);
    [loop] for (int i = 0; i < 250; i++) {
        [loop] for (int j = 0; j < 250; j++) { c.rgb += sin(c.gbr * amount + i * j) * 0.01; c = c.gbra * 1.01; }
    }
    return c;
}
"""


@pytest.mark.parametrize("source", [
    (Path(__file__).resolve().parents[2] / "samples" / "blur" / "BoxBlur.fx").read_text(),  # fits: counted
    _heavy_ps2(6),  # past 64 slots: no .ps, the estimate's warning and the back end's
    _heavy_ps2(200),  # the estimate's X5608, far past: refused before any back end
    EXECUTES_PAST_65535,  # fits 512 slots as rep loops, yet past 65535 executed: the estimate's SZ5613
    # an expression 600 operators deep: the estimate's X5608 before the back end's recursion gives up
    "sampler2D input : register(s0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR {\n    float4 c = tex2D(input, uv);\n"
    "    return " + " + ".join(["c.gbra * c.r"] * 600) + ";\n}\n",
])
def test_a_bytecode_build_without_glsl_reports_what_one_with_glsl_does(source):
    # Without GLSL the estimate waits for the .ps (pipeline._counts_instead): the same diagnostics
    # and counts either way, and the same bytes (the profile's limits: ps_3_0 for the tagged one).
    with_glsl = build_effect(source, "Effect.fx", BuildOptions(languages=(), bytecode=True))
    alone = build_effect(source, "Effect.fx", BuildOptions(languages=(), bytecode=True, glsl=False))
    assert [d.format() for d in alone.diagnostics] == [d.format() for d in with_glsl.diagnostics]
    assert alone.bytecode == with_glsl.bytecode and alone.ok == with_glsl.ok
    counts = [(s.profile, s.arithmetic, s.texture, s.temporaries, s.constants, s.dependent_depth, s.executed)
              for s in (alone.compilation.slots, with_glsl.compilation.slots)]
    assert counts[0] == counts[1]


def test_a_bytecode_build_without_glsl_whose_ps_fits_runs_no_estimate():
    source = (Path(__file__).resolve().parents[2] / "samples" / "blur" / "BoxBlur.fx").read_text()
    alone = build_effect(source, "BoxBlur.fx", BuildOptions(languages=(), bytecode=True, glsl=False))
    assert alone.ok and alone.d3d9 is not None
    assert alone.compilation.slots.heaviest == ()  # the counts alone: no estimate's costliest lines
    assert alone.compilation.slots.texture == alone.d3d9.texture == 16


ESCAPING = """sampler2D input : register(s0);
float Gain : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 z = uv;
    float n = 0;
    %s for (int i = 0; i < 200; i++)
    {
        z = float2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + uv * Gain;
        if (dot(z, z) > 4.0)
            break;
        n += 1;
    }
    return float4(n / 200.0, z, 1) * tex2D(input, uv).a;
}
"""


def test_a_ps_3_0_loop_past_512_slots_unrolled_is_a_rep_with_its_count_in_a_defi_and_breakc_exits():
    shader, errors = emitted(ESCAPING % "", "ps_3_0")
    assert shader is not None, errors
    text = listing_of(shader.bytecode)
    assert "defi i0, 200, 0, 0, 0" in text
    assert text.count("rep i0\n") == 1 and text.count("endrep") == 1  # i0 unswizzled, as fxc writes it
    assert "break_" in text  # the data-dependent exit
    assert shader.arithmetic + shader.texture < 64


def test_an_unroll_attribute_keeps_the_loop_unrolled_and_past_512_slots_it_is_x5608():
    shader, errors = emitted((ESCAPING % "[unroll]").replace("200", "80"), "ps_3_0")  # 200: the front end refuses it
    assert shader is None and len(errors) == 1 and "error X5608" in errors[0]


def test_ps_2_0_never_gets_a_rep():
    shader, errors = emitted((ESCAPING % "").replace("200", "3"))
    assert shader is not None, errors
    assert "rep" not in listing_of(shader.bytecode)


ARRAY_TAIL = ("float2 offsets[31];\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n{\n"
              "    float x = uv.x * 0.11 + uv.y * 0.22 + offsets[0].x * 0.33 + offsets[1].y * 0.44;\n"
              "    return float4(x * 0.55, x * 0.66 + 0.77, x * 0.88 + 0.99, 1.5 + x * 1.25);\n}\n")


def test_literals_take_the_registers_of_an_array_tail_the_code_never_reads_when_nothing_else_is_left():
    # as fxc writes the DirectX SDK's HDRLighting: a 16-offset array read to element 8, the
    # literals in the registers after it
    shader, diags = emitted(ARRAY_TAIL)
    assert shader is not None, diags
    listing = listing_of(shader.bytecode)
    assert "offsets      c0       2" in listing  # the CTAB: the two elements read, not the defs after them
    defs = [line.split()[1].rstrip(",") for line in listing.splitlines() if line.strip().startswith("def ")]
    assert len(defs) >= 2 and all(int(d[1:]) >= 2 for d in defs)  # in the unread tail, never c0/c1


def test_an_estimate_past_the_limits_is_not_said_when_the_real_count_fits():
    source = ARRAY_TAIL
    estimated = build_effect(source, "Effect.fx", BuildOptions(languages=()))
    assert "SZ5612" in [d.code for d in estimated.diagnostics]  # the whole array counted, and the literals
    real = build_effect(source, "Effect.fx", BuildOptions(languages=(), bytecode=True))
    assert real.bytecode is not None and "SZ5612" not in [d.code for d in real.diagnostics]


HALF_SHADER = (Path(__file__).resolve().parents[1] / "compiler" / "diff_corpus" / "half_precision.fx").read_text()


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
def test_arithmetic_on_half_values_is_partial_precision_and_float_arithmetic_is_not(profile: str):
    shader, diags = emitted(HALF_SHADER, profile)
    assert shader is not None, diags
    ops = [line.split()[0] for line in listing_of(shader.bytecode).splitlines()
           if line.startswith("    ") and not line.strip().startswith(("def", "dcl"))]
    assert {"dp3_pp", "add_pp", "mad_pp"} <= set(ops)  # g and the half lerp
    assert any(op == "mul" for op in ops) and "mul_pp" not in ops  # `* 1.5` is float: full precision
    assert not any(op.startswith("texld_pp") for op in ops)


def test_a_ps_2_0_vector_no_one_swizzle_reads_is_gathered_in_the_fewest_movs():
    # float4(t.x, t.y, t.w, t.w): identity serves x, y and w, a replicate serves z (fxc's listing
    # of the DirectX SDK's HDRCubeMap light shader: 3 slots with the output's mov)
    source = "float4 main(float4 t : TEXCOORD1) : COLOR\n{\n    return t.xyww;\n}\n"
    shader, diags = emitted(source)
    assert shader is not None, diags
    movs = [line.strip() for line in listing_of(shader.bytecode).splitlines() if line.strip().startswith("mov")]
    assert movs == ["mov r0.xyw, t1", "mov r0.z, t1.w", "mov oC0, r0"]


def test_neighbouring_scalar_products_into_one_register_become_one_vector_instruction():
    # float4(c.r * s, c.g * s, c.b * s, 1) in ps_3_0: one mul of .xyz, as fxc writes the DirectX
    # SDK's HDRPipeline source shader
    source = ("float s : register(c0);\nfloat4 main(float4 c : TEXCOORD0) : COLOR\n{\n"
              "    return float4(c.r * s, c.g * s, c.b * s, 1);\n}\n")
    shader, diags = emitted(source, "ps_3_0")
    assert shader is not None, diags
    body = [line.strip() for line in listing_of(shader.bytecode).splitlines()
            if line.strip().startswith(("mul", "mov", "mad"))]
    assert body[0] == "mul oC0.xyz, v0, c0.x" and len(body) == 2
