/// <class>ColorBlendEffect</class>
/// <description>Color blend mode: the top layer's hue and saturation with the base layer's luminosity; good for tinting.</description>
/// <profile>ps_3_0</profile>

// Photoshop's "Color" blend mode as a two-input effect.
// input (s0) is the top (blend) layer, BaseLayer (s1) the layer underneath; both arrive
// premultiplied, as WPF delivers every sampler.
//
// With straight colours Cs (top) and Cb (base) and alphas as, ab:
//   B(Cb, Cs) = SetLum(Cs, Lum(Cb))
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

// Rec. 601 luma weights, as Photoshop's non-separable modes use them.
float Lum(float3 c)
{
    return dot(c, float3(0.3, 0.59, 0.11));
}

// Moves a colour's luminosity to l, then pulls out-of-gamut channels back towards the grey of
// that luminosity so the hue survives.
float3 SetLum(float3 c, float l)
{
    c += l - Lum(c);
    float lum = Lum(c);
    float lo = min(min(c.r, c.g), c.b);
    float hi = max(max(c.r, c.g), c.b);
    if (lo < 0)
        c = lum + (c - lum) * lum / max(lum - lo, 0.0001);
    if (hi > 1)
        c = lum + (c - lum) * (1 - lum) / max(hi - lum, 0.0001);
    return c;
}


float3 Blend(float3 b, float3 s)
{
    return SetLum(s, Lum(b));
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
