/// <class>RadialGradientEffect</class>
/// <description>Fills the element with a round colour gradient spreading from a centre, inside the element's own shape.</description>

/// <summary>Centre of the gradient.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius at which the outer colour is reached, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.6</defaultValue>
float Radius : register(c1);

/// <summary>Colour at the centre.</summary>
/// <defaultValue>#FFFFF3B0</defaultValue>
float4 InnerColor : register(c2);

/// <summary>Colour at and beyond the radius.</summary>
/// <defaultValue>#FF6A1B4D</defaultValue>
float4 OuterColor : register(c3);

/// <summary>Width / height of the element, so the gradient is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float t = saturate(length((uv - Center) * float2(AspectRatio, 1.0)) / Radius);
    float4 col = lerp(InnerColor, OuterColor, t);
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
