/// <class>ThresholdEffect</class>
/// <description>Turns every pixel pure black or pure white depending on its brightness, with an optional soft edge.</description>

/// <summary>Brightness above which a pixel becomes white.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Threshold : register(c0);

/// <summary>Width of the soft transition around the threshold (0 gives a hard edge).</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.02</defaultValue>
float Softness : register(c1);

/// <summary>Colour for the dark side.</summary>
/// <defaultValue>#FF000000</defaultValue>
float4 DarkColor : register(c2);

/// <summary>Colour for the bright side.</summary>
/// <defaultValue>#FFFFFFFF</defaultValue>
float4 LightColor : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float luma = dot(c.rgb / max(c.a, 0.0001), float3(0.299, 0.587, 0.114));
    // The max() keeps the ramp finite when Softness is 0 (a hard step).
    float half_width = max(Softness, 0.0001) * 0.5;
    float t = saturate((luma - Threshold + half_width) / (2.0 * half_width));
    float4 col = lerp(DarkColor, LightColor, t);
    // The output colour's own alpha and the input's coverage both apply.
    float a = col.a * c.a;
    return float4(col.rgb * a, a);
}
