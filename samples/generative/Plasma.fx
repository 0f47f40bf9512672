/// <class>PlasmaEffect</class>
/// <description>The classic demo-scene plasma: interfering sine waves mapped through a cycling colour palette; animate Time.</description>
/// <profile>ps_3_0</profile>

/// <summary>Animation time in seconds.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>1</defaultValue>
float Time : register(c0);

/// <summary>Size of the blobs: waves across the element's height.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>3</defaultValue>
float Scale : register(c1);

/// <summary>How quickly the palette cycles through the waves.</summary>
/// <minValue>0.1</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1</defaultValue>
float ColorSpread : register(c2);

/// <summary>Width / height of the element, so the blobs are round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = (uv - 0.5) * float2(AspectRatio, 1.0) * Scale * 6.2831853;
    // Four waves: two straight, one diagonal, one circular around a moving
    // point. Their sum has the familiar blobby interference pattern.
    float v = sin(p.x + Time);
    v += sin(p.y * 0.8 - Time * 1.3);
    v += sin((p.x + p.y) * 0.6 + Time * 0.7);
    float2 q = p + 3.0 * float2(sin(Time * 0.5), cos(Time * 0.4));
    v += sin(length(q) + Time);
    // Palette: three phase-shifted cosines of the same value.
    float t = v * 0.25 * ColorSpread;
    float3 rgb = 0.5 + 0.5 * cos(6.2831853 * (t + float3(0.0, 0.33, 0.67)));
    float a = tex2D(input, uv).a;
    return float4(rgb * a, a);
}
