/// <class>TwirlEffect</class>
/// <description>A soft whirlpool: the picture turns around a point by an amount that dies away smoothly (Gaussian falloff), with no visible rim.</description>

/// <summary>Centre of the whirlpool.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Distance over which the twirl fades, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.25</defaultValue>
float Radius : register(c1);

/// <summary>Rotation at the centre in radians.</summary>
/// <minValue>-12</minValue>
/// <maxValue>12</maxValue>
/// <defaultValue>3</defaultValue>
float Strength : register(c2);

/// <summary>Width / height of the element, so the twirl is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Gaussian falloff: the angle never quite reaches zero, so there is no
    // edge where the twisted and untouched picture meet.
    float angle = Strength * exp(-dot(d, d) / (Radius * Radius));
    float s;
    float c;
    sincos(angle, s, c);
    d = float2(d.x * c - d.y * s, d.x * s + d.y * c);
    return tex2D(input, Center + d / float2(AspectRatio, 1.0));
}
