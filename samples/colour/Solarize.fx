/// <class>SolarizeEffect</class>
/// <description>Inverts the tones brighter than a threshold, the Sabattier effect of partly re-exposed photographic film.</description>

/// <summary>Channel value above which tones are inverted.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.55</defaultValue>
float Threshold : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // Per channel: below the threshold keep, above it mirror (1 - x).
    // The curve jumps at the threshold unless it is 0.5; that break is the look.
    float3 above = step(Threshold, rgb);
    rgb = lerp(rgb, 1.0 - rgb, above);
    return float4(rgb * c.a, c.a);
}
