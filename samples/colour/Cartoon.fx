/// <class>CartoonColorEffect</class>
/// <description>Flattens the shading into a few bands of brightness while keeping (and boosting) the hue, like cel-painted animation.</description>

/// <summary>Number of brightness bands.</summary>
/// <minValue>2</minValue>
/// <maxValue>12</maxValue>
/// <defaultValue>4</defaultValue>
float Bands : register(c0);

/// <summary>Saturation multiplier applied to the flattened colour.</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1.4</defaultValue>
float Saturation : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float luma = dot(rgb, float3(0.299, 0.587, 0.114));
    // Quantise brightness only: dividing by the old luma and multiplying by the
    // banded one keeps the chroma ratios, i.e. the hue.
    float banded = (floor(luma * Bands) + 0.5) / Bands;
    rgb *= banded / max(luma, 0.02);
    float banded_luma = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = saturate(lerp(banded_luma.xxx, rgb, Saturation));
    return float4(rgb * c.a, c.a);
}
