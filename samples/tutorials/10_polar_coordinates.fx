/// <class>Lesson10TwirlEffect</class>
/// <description>Lesson 10: polar coordinates. Twirls the input around a centre by turning each pixel's angle.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 10 - Polar coordinates: angles and radii
// ---------------------------------------------------------------------------------------------
// Round effects (twirls, pinches, radial wipes) are easiest to think about in polar
// coordinates: a distance r from the centre and an angle. length() gives r, atan2(y, x) the
// angle in radians (-pi..pi). To go back, x = r cos(angle), y = r sin(angle); sincos()
// computes both at once.
//
// A twirl keeps r and adds to the angle, more near the centre than further out. Rather than
// convert back and forth, we rotate the offset vector directly with a 2D rotation:
//     (x cos a - y sin a,  x sin a + y cos a)
// which is the same thing without atan2.
// ---------------------------------------------------------------------------------------------

/// <summary>Turn at the centre, in radians.</summary>
/// <minValue>-10</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>3</defaultValue>
float Angle : register(c0);

/// <summary>Radius of the twirled disc.</summary>
/// <minValue>0.05</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.45</defaultValue>
float Radius : register(c1);

/// <summary>Centre of the twirl.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv - Center;
    float r = length(p);

    // 1 at the centre, 0 at the rim and beyond; squaring makes the falloff gentler at the rim.
    float t = saturate(1 - r / Radius);
    float a = Angle * t * t;

    float s, c;
    sincos(a, s, c);
    float2 turned = float2(p.x * c - p.y * s, p.x * s + p.y * c);
    return tex2D(input, Center + turned);
}
