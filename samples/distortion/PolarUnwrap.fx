/// <class>PolarUnwrapEffect</class>
/// <description>The inverse of the polar wrap: unrolls the picture around a centre into a strip, angle across and distance from the centre down.</description>

/// <summary>The centre the picture is unrolled around.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Distance from the centre shown at the bottom edge, in units of the element's height.</summary>
/// <minValue>0.05</minValue>
/// <maxValue>1.5</maxValue>
/// <defaultValue>0.5</defaultValue>
float Radius : register(c1);

/// <summary>Where the unrolling starts, in turns (0 is straight up).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float Rotation : register(c2);

/// <summary>Width / height of the element, so the circles are round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // x across the strip is the angle clockwise from straight up, y the
    // radius: the centre is the top edge, Radius the bottom edge.
    float angle = (uv.x + Rotation) * 6.2831853;
    float s;
    float c;
    sincos(angle, s, c);
    float2 d = float2(s, -c) * uv.y * Radius;
    return tex2D(input, Center + d / float2(AspectRatio, 1.0));
}
