/// <class>HsvWheelEffect</class>
/// <description>Draws an HSV colour wheel: hue goes round, saturation grows from the white centre to the rim, value is a parameter.</description>

/// <summary>Value (brightness) of the whole wheel.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Value : register(c0);

/// <summary>Radius of the wheel, in units of the element's height.</summary>
/// <minValue>0.05</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.45</defaultValue>
float Radius : register(c1);

/// <summary>Width / height of the element, so the wheel is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - 0.5) * float2(AspectRatio, 1.0);
    float r = length(d) / Radius;
    // Hue 0 (red) to the right, increasing anticlockwise on screen (y grows downwards).
    float hue = frac(atan2(-d.y, d.x) / 6.2831853 + 1.0);
    // Fully saturated colour of this hue: each channel is a trapezoid wave
    // over the hue circle, offset by a third of a turn.
    float3 pure = saturate(abs(frac(hue + float3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0);
    float3 rgb = Value * lerp(float3(1.0, 1.0, 1.0), pure, saturate(r));
    // Anti-aliased rim: coverage falls from 1 to 0 over a small band.
    float a = (1.0 - smoothstep(0.98, 1.0, r)) * tex2D(input, uv).a;
    return float4(rgb * a, a);
}
