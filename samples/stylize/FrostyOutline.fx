// Profile: ps_2_0
/// <class>FrostyOutlineEffect</class>
/// <description>Coats the edges of the picture in glittering frost: icy white outlines with a crystalline, jittered texture over a cooled picture.</description>

/// <summary>Brightness of the frost on the edges.</summary>
/// <minValue>0</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>4</defaultValue>
float FrostStrength : register(c0);

/// <summary>How far the crystals scatter the outline, in pixels of the input.</summary>
/// <minValue>0</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>2.5</defaultValue>
float Scatter : register(c1);

/// <summary>Colour of the frost.</summary>
/// <defaultValue>#FFE0F4FF</defaultValue>
float4 FrostColor : register(c2);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    // Jitter the sample point by a per-pixel pseudo-random offset: the edge
    // found there breaks into scattered grains, like ice crystals.
    float2 cell = floor(uv * InputSize);
    float2 jitter = frac(sin(float2(dot(cell, float2(127.1, 311.7)), dot(cell, float2(269.5, 183.3)))) * 43758.5453) - 0.5;
    float2 p = uv + jitter * Scatter * px;
    const float3 luma = float3(0.299, 0.587, 0.114);
    float gx = dot(tex2D(input, p + float2(px.x, 0)).rgb - tex2D(input, p - float2(px.x, 0)).rgb, luma);
    float gy = dot(tex2D(input, p + float2(0, px.y)).rgb - tex2D(input, p - float2(0, px.y)).rgb, luma);
    float frost = saturate(sqrt(gx * gx + gy * gy) * FrostStrength);

    float4 c = tex2D(input, uv);
    // Cool the picture underneath: less red, a little more blue.
    float3 cooled = c.rgb * float3(0.8, 0.95, 1.1);
    float3 rgb = lerp(min(cooled, c.a), FrostColor.rgb, frost);
    float a = max(c.a, frost);
    return float4(min(rgb, a), a);
}
