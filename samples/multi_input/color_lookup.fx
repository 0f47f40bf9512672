/// <class>ColorLookupMapEffect</class>
/// <description>Recolours the input through a 256x1 colour map: each pixel's brightness picks a colour from the map (a gradient map).</description>

// A lookup table in a texture: brightness 0 reads the map's left end, 1 its right end.
// The sample positions are the texel centres, (i + 0.5) / 256, so 0 and 1 hit the first and
// last entries exactly instead of blending with the clamp border.

/// <summary>How much of the recoloured picture is shown (0 = the original).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Strength : register(c0);

sampler2D input : register(s0);
/// <summary>A 256x1 colour map (heat, rainbow, sepia...).</summary>
sampler2D ColorMap : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // Work on the straight colour so that transparency does not darken the lookup.
    float3 straight = c.rgb / max(c.a, 0.0001);
    float brightness = dot(straight, float3(0.2126, 0.7152, 0.0722));
    float u = saturate(brightness) * (255.0 / 256.0) + 0.5 / 256.0;
    float3 mapped = tex2D(ColorMap, float2(u, 0.5)).rgb;
    return float4(lerp(straight, mapped, Strength) * c.a, c.a);
}
