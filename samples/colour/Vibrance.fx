/// <class>VibranceEffect</class>
/// <description>Boosts the saturation of dull colours more than that of already vivid ones, so skin tones do not turn garish.</description>

/// <summary>Strength of the boost (negative values mute dull colours).</summary>
/// <minValue>-1</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.8</defaultValue>
float Vibrance : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float hi = max(rgb.r, max(rgb.g, rgb.b));
    float lo = min(rgb.r, min(rgb.g, rgb.b));
    // Chroma (hi - lo) near 0 means a dull colour: it gets the full boost.
    float boost = 1.0 + Vibrance * (1.0 - (hi - lo));
    float luma = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = saturate(lerp(luma.xxx, rgb, boost));
    return float4(rgb * c.a, c.a);
}
