/// <class>DuotoneEffect</class>
/// <description>Maps the brightness of the picture onto a gradient between two inks, as in two-colour printing.</description>

/// <summary>Ink for the shadows.</summary>
/// <defaultValue>#FF1D2B5A</defaultValue>
float4 ShadowColor : register(c0);

/// <summary>Ink for the highlights.</summary>
/// <defaultValue>#FFF7C873</defaultValue>
float4 HighlightColor : register(c1);

/// <summary>Contrast of the brightness before mapping (1 unchanged).</summary>
/// <minValue>0.2</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1.2</defaultValue>
float Contrast : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float luma = dot(c.rgb / max(c.a, 0.0001), float3(0.299, 0.587, 0.114));
    luma = saturate((luma - 0.5) * Contrast + 0.5);
    float3 rgb = lerp(ShadowColor.rgb, HighlightColor.rgb, luma);
    return float4(rgb * c.a, c.a);
}
