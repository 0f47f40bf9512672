/// <class>ColorReplaceEffect</class>
/// <description>Replaces one colour (and those near it) with another, keeping the shading of the original.</description>

/// <summary>The colour to look for.</summary>
/// <defaultValue>#FF3070C0</defaultValue>
float4 TargetColor : register(c0);

/// <summary>The colour that takes its place.</summary>
/// <defaultValue>#FFC04030</defaultValue>
float4 ReplacementColor : register(c1);

/// <summary>How far (RGB distance) a colour may be from the target and still be replaced.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.4</defaultValue>
float Tolerance : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float d = distance(rgb, TargetColor.rgb);
    // Full replacement well inside the tolerance, fading out at its edge,
    // so the boundary is not a hard cut.
    float w = 1.0 - smoothstep(Tolerance * 0.5, Tolerance + 0.0001, d);
    // Shifting by the difference (instead of painting the flat replacement)
    // keeps the light and shade of the original.
    rgb = saturate(rgb + (ReplacementColor.rgb - TargetColor.rgb) * w);
    return float4(rgb * c.a, c.a);
}
