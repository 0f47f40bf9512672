/// <class>AngularGradientEffect</class>
/// <description>A conic gradient: the colour sweeps around a centre like the hand of a clock, from one colour to another and back.</description>

/// <summary>Centre of the sweep.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Turn of the gradient, in degrees.</summary>
/// <minValue>0</minValue>
/// <maxValue>360</maxValue>
/// <defaultValue>0</defaultValue>
float Rotation : register(c1);

/// <summary>First colour (straight up, at Rotation 0).</summary>
/// <defaultValue>#FF0F4C81</defaultValue>
float4 ColorA : register(c2);

/// <summary>Second colour (half a turn round).</summary>
/// <defaultValue>#FFFFD166</defaultValue>
float4 ColorB : register(c3);

/// <summary>Width / height of the element, so the angles are true.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Angle clockwise from straight up, in turns [0, 1).
    float turns = frac(atan2(d.x, -d.y) / 6.2831853 + 1.0 - Rotation / 360.0);
    // A to B and back to A: a triangle wave, so there is no seam at the top.
    float t = 1.0 - abs(turns * 2.0 - 1.0);
    float4 col = lerp(ColorA, ColorB, t);
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
