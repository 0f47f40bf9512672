/// <class>RippleEffect</class>
/// <description>Circular waves spread out from a point, as if a stone dropped into water; animate Phase to make them travel.</description>

/// <summary>Centre of the ripples (0,0 top-left, 1,1 bottom-right).</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>How far the waves push the picture, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.015</defaultValue>
float Amplitude : register(c1);

/// <summary>Number of waves per unit of distance.</summary>
/// <minValue>1</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>40</defaultValue>
float Frequency : register(c2);

/// <summary>Phase of the waves in radians; animate it to move them outwards.</summary>
/// <minValue>0</minValue>
/// <maxValue>6.2832</maxValue>
/// <defaultValue>0</defaultValue>
float Phase : register(c3);

/// <summary>Width / height of the element, so the rings are round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Measure in a square space so distance is the same in x and y.
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float r = length(d);
    float2 dir = d / max(r, 0.0001);
    // Waves fade with distance, like energy spreading over a growing ring.
    float wave = sin(r * Frequency - Phase) * Amplitude / (1.0 + 4.0 * r);
    float2 offset = dir * wave / float2(AspectRatio, 1.0);
    return tex2D(input, uv + offset);
}
