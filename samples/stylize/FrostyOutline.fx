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

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Two independent values in [0, 1) per cell: the second lane starts from a salted x.
float2 hash2(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float2(0.0, 101.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    // Jitter the sample point by a per-pixel pseudo-random offset: the edge
    // found there breaks into scattered grains, like ice crystals.
    float2 cell = floor(uv * InputSize);
    float2 jitter = hash2(cell) - 0.5;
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
