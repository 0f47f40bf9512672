/// <class>PivotEffect</class>
/// <description>Turns and scales the picture about a pivot point of your choice; the pivot stays fixed on screen.</description>

/// <summary>The point the picture turns around.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.3,0.7</defaultValue>
float2 Pivot : register(c0);

/// <summary>Rotation in degrees (clockwise on screen).</summary>
/// <minValue>-180</minValue>
/// <maxValue>180</maxValue>
/// <defaultValue>20</defaultValue>
float Angle : register(c1);

/// <summary>Scale about the pivot (1 unchanged).</summary>
/// <minValue>0.1</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1</defaultValue>
float Scale : register(c2);

/// <summary>Width / height of the element, so the rotation does not shear.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Pivot) * float2(AspectRatio, 1.0);
    float s;
    float c;
    // To draw the picture turned by +Angle, look up the source by -Angle.
    sincos(radians(-Angle), s, c);
    d = float2(d.x * c - d.y * s, d.x * s + d.y * c) / Scale;
    float2 src = Pivot + d / float2(AspectRatio, 1.0);
    // Outside the original picture there is nothing: transparent.
    float inside = step(0.0, src.x) * step(src.x, 1.0) * step(0.0, src.y) * step(src.y, 1.0);
    return tex2D(input, src) * inside;
}
