/// <class>SepiaEffect</class>
/// <description>Gives the picture the warm brown cast of an old sepia-toned photograph.</description>

/// <summary>Strength of the toning: 0 keeps the original, 1 is full sepia.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.9</defaultValue>
float Amount : register(c0);

/// <summary>The tone that mid-grey turns into.</summary>
/// <defaultValue>#FFA57B4A</defaultValue>
float4 Tone : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float luma = dot(rgb, float3(0.299, 0.587, 0.114));
    // A quadratic per channel through (0, 0), (0.5, Tone) and (1, 1):
    // black stays black, white stays white, mid-grey takes the tone.
    float3 a = 4.0 * Tone.rgb - 1.0;
    float3 toned = saturate(luma * (a + (1.0 - a) * luma));
    rgb = lerp(rgb, toned, Amount);
    return float4(rgb * c.a, c.a);
}
