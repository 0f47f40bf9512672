/// <class>DisplacementMapEffect</class>
/// <description>Shifts every pixel of the input by an amount read from a displacement map's red and green channels.</description>

// The map's red channel moves pixels horizontally, green vertically; 0.5 (mid grey) means no
// move, 0 and 1 the largest move in either direction. The map is read in straight colour.

/// <summary>Largest shift, as a fraction of the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.2</maxValue>
/// <defaultValue>0.04</defaultValue>
float Scale : register(c0);

/// <summary>Repeats of the map across the picture.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>1</defaultValue>
float Tiling : register(c1);

sampler2D input : register(s0);
/// <summary>The displacement map (red = x shift, green = y shift, mid grey = none).</summary>
sampler2D DisplacementMap : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 m = tex2D(DisplacementMap, frac(uv * Tiling));
    float2 shift = (m.rg / max(m.a, 0.0001) - 0.5) * 2 * Scale;
    return tex2D(input, uv + shift);
}
