/// <class>BrightnessContrastEffect</class>
/// <description>Lifts or lowers the brightness and stretches or squeezes the contrast around mid-grey.</description>

/// <summary>Amount added to every channel (-1 black, 0 unchanged, 1 white).</summary>
/// <minValue>-1</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.05</defaultValue>
float Brightness : register(c0);

/// <summary>Contrast factor around mid-grey (0 flat grey, 1 unchanged).</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1.25</defaultValue>
float Contrast : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // Contrast pivots on 0.5 so mid-grey keeps its value.
    rgb = saturate((rgb - 0.5) * Contrast + 0.5 + Brightness);
    return float4(rgb * c.a, c.a);
}
