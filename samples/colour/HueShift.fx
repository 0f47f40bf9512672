/// <class>HueShiftEffect</class>
/// <description>Rotates every hue around the colour wheel, keeping brightness and saturation.</description>

/// <summary>Rotation of the hue in degrees.</summary>
/// <minValue>-180</minValue>
/// <maxValue>180</maxValue>
/// <defaultValue>120</defaultValue>
float HueShift : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // A hue rotation is a rotation of the RGB cube around its grey diagonal
    // k = (1,1,1)/sqrt(3). Rodrigues' formula:
    // v' = v cos t + (k x v) sin t + k (k . v)(1 - cos t).
    float s;
    float co;
    sincos(radians(HueShift), s, co);
    const float3 k = float3(0.57735, 0.57735, 0.57735);
    float3 rotated = rgb * co + cross(k, rgb) * s + k * dot(k, rgb) * (1.0 - co);
    rgb = saturate(rotated);
    return float4(rgb * c.a, c.a);
}
