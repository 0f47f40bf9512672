/// <class>KaleidoscopeEffect</class>
/// <description>Repeats one wedge of the picture around a point with mirrored copies, like the view down a kaleidoscope.</description>

/// <summary>Centre of the kaleidoscope.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Number of wedges (each mirrored pair counts as two).</summary>
/// <minValue>2</minValue>
/// <maxValue>24</maxValue>
/// <defaultValue>8</defaultValue>
float Segments : register(c1);

/// <summary>Turn of the wedge being copied, in radians.</summary>
/// <minValue>0</minValue>
/// <maxValue>6.2832</maxValue>
/// <defaultValue>0.4</defaultValue>
float Rotation : register(c2);

/// <summary>Width / height of the element, so the wedges are even.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float wedge = 6.2831853 / Segments;
    float angle = atan2(d.y, d.x);
    // Fold the angle into one wedge, mirroring every other one, so neighbours
    // meet without a seam: a triangle wave with period 2 * wedge.
    float t = frac(angle / (2.0 * wedge)) * 2.0;
    float folded = (1.0 - abs(t - 1.0)) * wedge + Rotation;
    float s;
    float c;
    sincos(folded, s, c);
    float2 src = float2(c, s) * length(d);
    return tex2D(input, Center + src / float2(AspectRatio, 1.0));
}
