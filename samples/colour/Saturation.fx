/// <class>SaturationEffect</class>
/// <description>Makes colours more vivid or washes them out towards grey.</description>

/// <summary>0 is grey, 1 unchanged, above 1 more vivid.</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1.6</defaultValue>
float Saturation : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float luma = dot(rgb, float3(0.2126, 0.7152, 0.0722));
    // Extrapolating away from grey increases saturation at constant luma.
    rgb = saturate(lerp(luma.xxx, rgb, Saturation));
    return float4(rgb * c.a, c.a);
}
