/// <class>StripesEffect</class>
/// <description>Fills the element with parallel bands of two colours at any angle, with adjustable width and soft or hard edges.</description>

/// <summary>Number of stripe pairs across the element's height.</summary>
/// <minValue>1</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>8</defaultValue>
float StripeCount : register(c0);

/// <summary>Angle of the stripes in degrees.</summary>
/// <minValue>0</minValue>
/// <maxValue>180</maxValue>
/// <defaultValue>30</defaultValue>
float Angle : register(c1);

/// <summary>Fraction of each pair taken by the first colour.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Duty : register(c2);

/// <summary>Softness of the edges, as a fraction of a stripe pair.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.02</defaultValue>
float Softness : register(c3);

/// <summary>First colour.</summary>
/// <defaultValue>#FFE63946</defaultValue>
float4 ColorA : register(c4);

/// <summary>Second colour.</summary>
/// <defaultValue>#FFF1FAEE</defaultValue>
float4 ColorB : register(c5);

/// <summary>Width / height of the element, so the angle is true.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c6);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float s;
    float c;
    sincos(radians(Angle), s, c);
    float2 p = uv * float2(AspectRatio, 1.0);
    // Distance across the stripes, in stripe pairs.
    float x = frac(dot(p, float2(-s, c)) * StripeCount);
    float soft = max(Softness, 0.0001);
    // 1 inside [0, Duty], with soft ramps at both ends (also the wrap at 1).
    float inside = smoothstep(0.0, soft, x) * (1.0 - smoothstep(Duty, Duty + soft, x));
    float4 col = lerp(ColorB, ColorA, inside);
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
