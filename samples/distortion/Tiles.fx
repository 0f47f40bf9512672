/// <class>TilesEffect</class>
/// <description>Repeats the whole picture as a grid of small tiles separated by grout lines.</description>

/// <summary>Number of tiles across and down.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>20,20</maxValue>
/// <defaultValue>3,3</defaultValue>
float2 TileCount : register(c0);

/// <summary>Width of the grout as a fraction of a tile.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.3</maxValue>
/// <defaultValue>0.04</defaultValue>
float GroutWidth : register(c1);

/// <summary>Colour of the grout.</summary>
/// <defaultValue>#FF303030</defaultValue>
float4 GroutColor : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 local = frac(uv * TileCount);
    // Shrink the tile so the grout takes GroutWidth of it, half on each side.
    float2 inner = (local - GroutWidth * 0.5) / (1.0 - GroutWidth);
    float2 inside = step(0.0, inner) * step(inner, 1.0);
    float4 tile = tex2D(input, inner);
    float4 grout = float4(GroutColor.rgb * GroutColor.a, GroutColor.a);
    return lerp(grout, tile, inside.x * inside.y);
}
