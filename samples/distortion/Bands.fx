// Profile: ps_2_0
/// <class>BandsEffect</class>
/// <description>Slices the picture into horizontal strips and slides each one sideways by its own amount, like a glitching video signal.</description>

/// <summary>Number of strips down the element.</summary>
/// <minValue>1</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>12</defaultValue>
float BandCount : register(c0);

/// <summary>Largest sideways shift, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.04</defaultValue>
float Offset : register(c1);

/// <summary>Seed of the pattern; animate it to make the strips jump.</summary>
/// <minValue>0</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>3</defaultValue>
float Seed : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float band = floor(uv.y * BandCount);
    // A cheap per-band pseudo-random number in [-1, 1]: the fractional part
    // of a large multiple of a sine scrambles neighbouring bands.
    float r = frac(sin(band * 12.9898 + Seed * 78.233) * 43758.5453) * 2.0 - 1.0;
    return tex2D(input, uv + float2(r * Offset, 0.0));
}
