/// <class>LevelsEffect</class>
/// <description>Photo-editor levels: remaps the input black and white points, bends the midtones and sets the output range.</description>

/// <summary>Input value that becomes black.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.06</defaultValue>
float InputBlack : register(c0);

/// <summary>Input value that becomes white.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.92</defaultValue>
float InputWhite : register(c1);

/// <summary>Midtone gamma: above 1 brightens the midtones, below 1 darkens them.</summary>
/// <minValue>0.2</minValue>
/// <maxValue>5</maxValue>
/// <defaultValue>1.15</defaultValue>
float Gamma : register(c2);

/// <summary>Darkest output value.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float OutputBlack : register(c3);

/// <summary>Brightest output value.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float OutputWhite : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // The max() keeps the division finite when both input points meet.
    float range = max(InputWhite - InputBlack, 0.0001);
    rgb = saturate((rgb - InputBlack) / range);
    rgb = pow(rgb, 1.0 / Gamma);
    rgb = lerp(OutputBlack.xxx, OutputWhite.xxx, rgb);
    return float4(rgb * c.a, c.a);
}
