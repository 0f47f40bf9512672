/// <class>HexPixelateEffect</class>
/// <description>Breaks the picture into flat-coloured hexagons, like a honeycomb mosaic.</description>

/// <summary>Distance between neighbouring hexagon centres, in units of the element's height.</summary>
/// <minValue>0.005</minValue>
/// <maxValue>0.25</maxValue>
/// <defaultValue>0.04</defaultValue>
float CellSize : register(c0);

/// <summary>Width / height of the element, so the hexagons are regular.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv * float2(AspectRatio, 1.0) / CellSize;
    // A hexagonal lattice is two rectangular lattices of period (1, sqrt 3),
    // the second shifted by half a period. The nearer of the two candidate
    // centres is the centre of the hexagon this point lies in.
    const float2 period = float2(1.0, 1.7320508);
    const float2 shift = float2(0.5, 0.8660254);
    float2 a = (floor(p / period) + 0.5) * period;
    float2 b = (floor((p - shift) / period) + 0.5) * period + shift;
    float2 da = p - a;
    float2 db = p - b;
    float2 centre = dot(da, da) < dot(db, db) ? a : b;
    return tex2D(input, centre * CellSize / float2(AspectRatio, 1.0));
}
