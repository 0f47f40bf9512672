/// <class>ToneMapFilmicEffect</class>
/// <description>A film-like tone curve (a rational fit of the ACES reference transform): punchy contrast, a toe in the shadows and soft highlight roll-off.</description>

/// <summary>Exposure multiplier applied before the curve.</summary>
/// <minValue>0.1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>1.6</defaultValue>
float Exposure : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 x = pow(saturate(c.rgb / max(c.a, 0.0001)), 2.2) * Exposure;
    // Krzysztof Narkowicz's published fit: x (a x + b) / (x (c x + d) + e),
    // an S-shaped curve that approaches 1 as x grows.
    float3 mapped = saturate((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14));
    float3 rgb = pow(mapped, 1.0 / 2.2);
    return float4(rgb * c.a, c.a);
}
