/// <class>DappledLightEffect</class>
/// <description>Sunlight through leaves: a noise texture, thresholded into patches, brightens and warms the input here and shades it there.</description>

// The light pattern is a cloud/noise texture read at two scales and drifting in opposite
// directions (two layers of leaves), then pushed through a smoothstep so it forms patches.

/// <summary>Movement of the leaves (animate it for a breeze).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.2</defaultValue>
float Time : register(c0);

/// <summary>Brightness of the sunlit patches.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.5</defaultValue>
float Sunlight : register(c1);

/// <summary>Darkening in the shade.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Shade : register(c2);

/// <summary>Colour of the sunlight.</summary>
/// <defaultValue>#FFFFE2A8</defaultValue>
float4 LightColor : register(c3);

sampler2D input : register(s0);
/// <summary>Greyscale noise or clouds, tiled, that shapes the patches of light.</summary>
sampler2D LeafNoise : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float a = tex2D(LeafNoise, frac(uv * 1.3 + float2(Time, Time * 0.4))).r;
    float b = tex2D(LeafNoise, frac(uv * 2.1 - float2(Time * 0.7, Time * 0.2))).r;
    float patch = smoothstep(0.5, 0.8, a * 0.6 + b * 0.4);
    float4 c = tex2D(input, uv);
    float3 lit = c.rgb * (1 - Shade) + c.rgb * LightColor.rgb * Sunlight * 2 * patch;
    return float4(min(lit, c.a), c.a);
}
