/// <class>Lesson13HeatMapEffect</class>
/// <description>Lesson 13: lookup textures. Uses a 256x1 picture as a table to turn brightness into false colour.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 13 - Textures as tables
// ---------------------------------------------------------------------------------------------
// A texture does not have to be a picture: it can be a table of precomputed values. A 256x1
// colour strip turns any number from 0 to 1 into a colour with a single tex2D - a "gradient
// map" or colour lookup table. Complicated curves (heat maps, film looks, sepia ramps) cost
// one texture read instead of many arithmetic instructions, which matters within ps_2_0's
// limit of 64 arithmetic instructions.
//
// To hit the table's entries exactly, read at texel centres: entry i of n is at (i + 0.5) / n.
// Mapping 0..1 to 0.5/256 .. 255.5/256 does that for the first and last entries.
// ---------------------------------------------------------------------------------------------

/// <summary>Spreads or compresses the brightness range before the lookup.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1</defaultValue>
float Gain : register(c0);

sampler2D input : register(s0);
/// <summary>The colour table: a 256x1 strip, dark values on the left.</summary>
sampler2D Palette : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // Luma of the straight colour: the table is indexed by how bright the pixel looks.
    float luma = dot(c.rgb / max(c.a, 0.0001), float3(0.2126, 0.7152, 0.0722));
    float index = saturate((luma - 0.5) * Gain + 0.5);
    float3 mapped = tex2D(Palette, float2(index * (255.0 / 256.0) + 0.5 / 256.0, 0.5)).rgb;
    return float4(mapped * c.a, c.a);
}
