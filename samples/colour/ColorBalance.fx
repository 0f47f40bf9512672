/// <class>ColorBalanceEffect</class>
/// <description>Shifts the colour of the shadows, midtones and highlights separately, like the colour wheels of a grading tool.</description>

/// <summary>Colour pushed into the shadows; mid-grey (#FF808080) means no change.</summary>
/// <defaultValue>#FF7088A8</defaultValue>
float4 Shadows : register(c0);

/// <summary>Colour pushed into the midtones; mid-grey (#FF808080) means no change.</summary>
/// <defaultValue>#FF808080</defaultValue>
float4 Midtones : register(c1);

/// <summary>Colour pushed into the highlights; mid-grey (#FF808080) means no change.</summary>
/// <defaultValue>#FFA88C68</defaultValue>
float4 Highlights : register(c2);

/// <summary>Overall strength of the three shifts.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float Strength : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float luma = dot(rgb, float3(0.299, 0.587, 0.114));
    // Three smooth weights that always add up to 1: (1-L)^2, 2L(1-L), L^2
    // (the quadratic Bernstein basis), so a neutral grade changes nothing.
    float inv = 1.0 - luma;
    float3 shift = (Shadows.rgb - 0.5) * (inv * inv)
                 + (Midtones.rgb - 0.5) * (2.0 * luma * inv)
                 + (Highlights.rgb - 0.5) * (luma * luma);
    rgb = saturate(rgb + shift * Strength);
    return float4(rgb * c.a, c.a);
}
