/// <class>MagnifyEffect</class>
/// <description>A round magnifying glass with a hard rim that enlarges the picture under it.</description>

/// <summary>Centre of the lens.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the lens, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.25</defaultValue>
float Radius : register(c1);

/// <summary>Magnification inside the lens.</summary>
/// <minValue>1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>2</defaultValue>
float Magnification : register(c2);

/// <summary>Width / height of the element, so the lens is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Inside the lens sample closer to the centre: the area shrinks by the
    // magnification, so what it shows looks bigger.
    float scale = length(d) < Radius ? 1.0 / Magnification : 1.0;
    return tex2D(input, Center + (uv - Center) * scale);
}
