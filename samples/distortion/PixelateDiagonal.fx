/// <class>DiagonalPixelateEffect</class>
/// <description>Breaks the picture into flat-coloured diamonds, a pixelation on a grid turned by 45 degrees.</description>

/// <summary>Size of a diamond along its diagonal, in units of the element's height.</summary>
/// <minValue>0.005</minValue>
/// <maxValue>0.25</maxValue>
/// <defaultValue>0.05</defaultValue>
float CellSize : register(c0);

/// <summary>Width / height of the element, so the diamonds are square.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv * float2(AspectRatio, 1.0) / CellSize;
    // (x + y, x - y) is the grid turned by 45 degrees (and scaled by sqrt 2);
    // snap to cell centres there, then turn back.
    float2 q = float2(p.x + p.y, p.x - p.y);
    q = floor(q) + 0.5;
    float2 centre = float2(q.x + q.y, q.x - q.y) * 0.5;
    return tex2D(input, centre * CellSize / float2(AspectRatio, 1.0));
}
