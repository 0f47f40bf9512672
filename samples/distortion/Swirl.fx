/// <class>SwirlEffect</class>
/// <description>Twists the picture around a point; the twist is strongest at the centre and fades to nothing at the edge of the swirl.</description>

/// <summary>Centre of the swirl.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the swirl, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1.5</maxValue>
/// <defaultValue>0.45</defaultValue>
float Radius : register(c1);

/// <summary>Rotation at the centre in radians (negative turns the other way).</summary>
/// <minValue>-12</minValue>
/// <maxValue>12</maxValue>
/// <defaultValue>4</defaultValue>
float Twist : register(c2);

/// <summary>Width / height of the element, so the swirl is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Falloff (1 - r/R)^2 has zero slope at the rim, so no crease shows there.
    float t = saturate(1.0 - length(d) / Radius);
    float angle = Twist * t * t;
    float s;
    float c;
    sincos(angle, s, c);
    // Rotating the offset vector avoids the cost of atan2.
    d = float2(d.x * c - d.y * s, d.x * s + d.y * c);
    return tex2D(input, Center + d / float2(AspectRatio, 1.0));
}
