/// <class>BrightExtractEffect</class>
/// <description>Keeps only the parts of the picture brighter than a threshold, rescaled to full range; the first stage of a bloom.</description>

/// <summary>Brightness below which everything turns black.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.99</maxValue>
/// <defaultValue>0.55</defaultValue>
float Threshold : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // Rescale [Threshold, 1] to [0, 1] so what survives keeps its full range.
    rgb = saturate((rgb - Threshold) / (1.0 - Threshold));
    return float4(rgb * c.a, c.a);
}
