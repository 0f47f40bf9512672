/// <class>RadialBlurEffect</class>
/// <description>Blurs the picture in circles around a point, as if it spun during the exposure (spin blur).</description>
/// <profile>ps_3_0</profile>

/// <summary>The centre of the spin.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Total angle of the spin in degrees.</summary>
/// <minValue>0</minValue>
/// <maxValue>90</maxValue>
/// <defaultValue>10</defaultValue>
float SpinAngle : register(c1);

/// <summary>Width / height of the element, so the circles are round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 aspect = float2(AspectRatio, 1.0);
    float2 d = (uv - Center) * aspect;
    // 24 taps over the arc from -SpinAngle/2 to +SpinAngle/2. Turning the
    // offset by a fixed small rotation each step needs one sincos in all.
    const int taps = 24;
    float s;
    float c;
    sincos(radians(SpinAngle) / (taps - 1), s, c);
    float s0;
    float c0;
    sincos(-radians(SpinAngle) * 0.5, s0, c0);
    float2 p = float2(d.x * c0 - d.y * s0, d.x * s0 + d.y * c0);
    float4 sum = 0;
    for (int i = 0; i < taps; i++)
    {
        sum += tex2Dlod(input, float4(Center + p / aspect, 0, 0));
        p = float2(p.x * c - p.y * s, p.x * s + p.y * c);
    }
    return sum / taps;
}
