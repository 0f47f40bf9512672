/// <class>LightenBlendEffect</class>
/// <description>Lighten blend mode: keeps the lighter of the two layers, channel by channel.</description>

// Photoshop's "Lighten" blend mode as a two-input effect.
// input (s0) is the top (blend) layer, BaseLayer (s1) the layer underneath; both arrive
// premultiplied, as WPF delivers every sampler.
//
// With straight colours Cs (top) and Cb (base) and alphas as, ab:
//   B(Cb, Cs) = max(Cb, Cs)
// and the result, premultiplied, is source-over where the overlap shows the blended colour:
//   rgb = (1 - ab) * as*Cs + (1 - as) * ab*Cb + as * ab * B(Cb, Cs)
//   a   = as + ab * (1 - as)
// Opacity scales the top layer (colour and alpha) before blending, like a layer's opacity.

/// <summary>Opacity of the top layer.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Opacity : register(c0);

sampler2D input : register(s0);
sampler2D BaseLayer : register(s1);

float3 Blend(float3 b, float3 s)
{
    return max(b, s);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 top = tex2D(input, uv) * Opacity;
    float4 base = tex2D(BaseLayer, uv);
    // Un-premultiply: the blend formulas work on straight colours.
    float3 cs = top.rgb / max(top.a, 0.0001);
    float3 cb = base.rgb / max(base.a, 0.0001);
    float3 mixed = saturate(Blend(cb, cs));
    float3 rgb = (1 - base.a) * top.rgb + (1 - top.a) * base.rgb + top.a * base.a * mixed;
    return float4(rgb, top.a + base.a * (1 - top.a));
}
