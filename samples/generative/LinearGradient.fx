/// <class>LinearGradientEffect</class>
/// <description>Fills the element with a straight colour gradient between two points, inside the element's own shape.</description>

/// <summary>Where the gradient starts (StartColor at and before it).</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0,0</defaultValue>
float2 StartPoint : register(c0);

/// <summary>Where the gradient ends (EndColor at and after it).</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>1,1</defaultValue>
float2 EndPoint : register(c1);

/// <summary>Colour at the start point.</summary>
/// <defaultValue>#FF1E3C72</defaultValue>
float4 StartColor : register(c2);

/// <summary>Colour at the end point.</summary>
/// <defaultValue>#FFF2A65A</defaultValue>
float4 EndColor : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Project the pixel onto the line from start to end: 0 at the start,
    // 1 at the end, constant along perpendicular lines.
    float2 axis = EndPoint - StartPoint;
    float t = saturate(dot(uv - StartPoint, axis) / max(dot(axis, axis), 0.000001));
    float4 col = lerp(StartColor, EndColor, t);
    // The element's alpha masks the fill, so it keeps the element's shape.
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
