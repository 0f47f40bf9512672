/// <class>PolarCoordinatesEffect</class>
/// <description>Wraps the rectangular picture round into a disc: its width becomes the angle and its height the radius, bottom edge at the centre, like a "tiny planet".</description>

/// <summary>Centre of the disc.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the disc, in units of the element's height.</summary>
/// <minValue>0.05</minValue>
/// <maxValue>1.5</maxValue>
/// <defaultValue>0.5</defaultValue>
float Radius : register(c1);

/// <summary>Turn of the disc, in turns (0 to 1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float Rotation : register(c2);

/// <summary>Width / height of the element, so the disc is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Angle measured from straight up, clockwise, in turns [0, 1).
    float turns = frac(atan2(d.x, -d.y) / 6.2831853 + 0.5 + Rotation);
    float r = length(d) / Radius;
    float2 src = float2(turns, 1.0 - r);
    // Beyond the rim there is no picture.
    return tex2D(input, src) * step(r, 1.0);
}
