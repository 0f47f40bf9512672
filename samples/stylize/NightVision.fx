// Profile: ps_2_0
/// <class>NightVisionEffect</class>
/// <description>The view through night-vision goggles: amplified green brightness, noise, and a round eyepiece mask.</description>

/// <summary>Light amplification.</summary>
/// <minValue>1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>2.2</defaultValue>
float Gain : register(c0);

/// <summary>Strength of the sensor noise.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.12</defaultValue>
float Noise : register(c1);

/// <summary>Animation time; changes the noise.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>0.5</defaultValue>
float Time : register(c2);

/// <summary>Width / height of the element, so the eyepiece is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float l = dot(c.rgb / max(c.a, 0.0001), float3(0.299, 0.587, 0.114));
    float n = frac(sin(dot(floor(uv * 400.0) + Time * 61.7, float2(12.9898, 78.233))) * 43758.5453);
    // Image intensifiers amplify, then saturate; the phosphor is green.
    float v = saturate(l * Gain + (n - 0.5) * Noise);
    float3 rgb = v * float3(0.35, 1.0, 0.4);
    // Round eyepiece with a soft dark rim.
    float r = length((uv - 0.5) * float2(AspectRatio, 1.0));
    rgb *= 1.0 - smoothstep(0.42, 0.5, r);
    return float4(rgb * c.a, c.a);
}
