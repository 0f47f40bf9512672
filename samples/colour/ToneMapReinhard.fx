/// <class>ToneMapReinhardEffect</class>
/// <description>Exposes the picture brighter and rolls the highlights off smoothly with Reinhard's extended operator instead of clipping them.</description>

/// <summary>Exposure multiplier applied before the curve.</summary>
/// <minValue>0.1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>1.8</defaultValue>
float Exposure : register(c0);

/// <summary>Exposed luminance that maps to pure white.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>16</maxValue>
/// <defaultValue>2.5</defaultValue>
float WhitePoint : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // Work in (approximately) linear light: decode the sRGB-ish gamma.
    float3 rgb = pow(saturate(c.rgb / max(c.a, 0.0001)), 2.2) * Exposure;
    // Map luminance only, then scale the colour by the same ratio, so hues do
    // not shift the way per-channel mapping would.
    float l = dot(rgb, float3(0.2126, 0.7152, 0.0722));
    float mapped = l * (1.0 + l / (WhitePoint * WhitePoint)) / (1.0 + l);
    rgb *= mapped / max(l, 0.0001);
    rgb = pow(saturate(rgb), 1.0 / 2.2);
    return float4(rgb * c.a, c.a);
}
