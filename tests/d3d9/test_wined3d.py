"""The `.ps` files this back end writes load and render in a real Direct3D 9 runtime (Wine's
wined3d, through tools/wined3d/psrender.c) as our GLSL previews show them, within 1/255.

Runs only where wine64, mingw-w64 and Xvfb are installed (the session fixture skips elsewhere;
CI relies on test_roundtrip.py). A few samples that cover the instruction selection here;
tools/wined3d/library.py and bench table 7 do the whole library.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from d3d9_helpers import build, job, picture, preview

ROOT = Path(__file__).resolve().parents[2]
SIZE = (32, 24)
SAMPLES = [
    ("colour/GrayscaleRec601.fx", "ps_2_0"),  # texld, dp3, lrp, def
    ("colour/HueShift.fx", "ps_2_0"),  # cmp selections, frc, rcp
    ("distortion/Ripple.fx", "ps_2_0"),  # sincos with its constants, dependent read
    ("blur/BoxBlur.fx", "ps_2_0"),  # 16 taps within ps_2_0's dependent-read rules
    ("blend/overlay.fx", "ps_2_0"),  # two inputs
    ("distortion/Ripple.fx", "ps_3_0"),  # dcl_texcoord v0, sincos's ps_3_0 form
    ("blur/GaussianBlur.fx", "ps_3_0"),
    ("generative/Mandelbrot.fx", "ps_3_0"),  # rep/endrep with a defi count, breakc on escape
    ("tutorials/15_ps_3_0_and_loops.fx", "ps_3_0"),  # nested reps of 255, breakc on the condition
]


@pytest.mark.parametrize(("sample", "profile"), SAMPLES, ids=[f"{s}-{p}" for s, p in SAMPLES])
def test_the_sample_renders_in_wined3d_as_in_the_preview(psrender, renderer, sample, profile):
    b, shader = build((ROOT / "samples" / sample).read_text(encoding="utf-8"), profile, Path(sample).name)
    inputs = {s.register: picture(*SIZE, seed=s.register + 1) for s in b.metadata.samplers}
    out = psrender.render([job(b, shader, SIZE, inputs)])[0]
    assert not isinstance(out, str), out
    want = preview(renderer, b, SIZE, inputs)
    assert np.abs(out.astype(int) - want.astype(int)).max() <= 1


def test_a_ps_past_the_end_token_is_refused_by_psrender_not_by_the_driver(psrender, renderer):
    b, shader = build("sampler2D s : register(s0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR { return tex2D(s, uv); }\n")
    truncated = job(b, shader, SIZE, {})
    truncated.bytecode = shader.bytecode[:-4]
    out = psrender.render([truncated])[0]
    assert isinstance(out, str) and out.startswith("fail 0 6")


# fxc's selections of test_fxc_selection.py, in a real runtime: a literal mad of an input, a
# normalize sharing its dot's dp3, a ps_2_0 bool tested as -c0.x
SELECTIONS = [
    ("float4 main(float2 t : TEXCOORD0) : COLOR\n{\n    return float4(t.x, 0, 1, t.y);\n}\n", "ps_2_0", {}),
    ("float4 main(float2 t : TEXCOORD0) : COLOR\n{\n    return float4(t.x, 0, 1, t.y);\n}\n", "ps_3_0", {}),
    # (psrender feeds TEXCOORD0 only: the normal is made from it)
    ("float3 light : register(c0);\nfloat4 main(float3 p : TEXCOORD0) : COLOR\n{\n"
     "    float3 l = light - p;\n    float3 n = p.zxy * 2 - 1;\n    float k = saturate(dot(normalize(l), n));\n"
     "    return float4(k, k, k, 1) / (1 + dot(l, l));\n}\n", "ps_2_0", {"light": (0.3, 0.7, 0.2)}),
    ("sampler2D input : register(s0);\nbool flag : register(c0);\nfloat4 main(float2 uv : TEXCOORD) : COLOR\n"
     "{\n    float4 c = tex2D(input, uv);\n    if (flag)\n        c.rgb *= uv.x;\n    return c;\n}\n",
     "ps_2_0", {"flag": True}),
]


@pytest.mark.parametrize(("source", "profile", "values"), SELECTIONS,
                         ids=["literal-mad-ps_2_0", "literal-mad-ps_3_0", "shared-dp3", "bool-in-c0"])
def test_fxcs_selections_render_in_wined3d_as_in_the_preview(psrender, renderer, source, profile, values):
    b, shader = build(source, profile)
    inputs = {s.register: picture(*SIZE, seed=s.register + 1) for s in b.metadata.samplers}
    out = psrender.render([job(b, shader, SIZE, inputs, values)])[0]
    assert not isinstance(out, str), out
    want = preview(renderer, b, SIZE, inputs, values)
    assert np.abs(out.astype(int) - want.astype(int)).max() <= 1
