/// <class>SmoothMagnifyEffect</class>
/// <description>A magnifying lens whose edge blends smoothly into the surrounding picture instead of a hard rim.</description>

/// <summary>Centre of the lens.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius inside which the full magnification applies (element heights).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.15</defaultValue>
float InnerRadius : register(c1);

/// <summary>Radius at which the picture is back to normal (element heights).</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.35</defaultValue>
float OuterRadius : register(c2);

/// <summary>Magnification at the centre.</summary>
/// <minValue>1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>2.5</defaultValue>
float Magnification : register(c3);

/// <summary>Width / height of the element, so the lens is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float r = length((uv - Center) * float2(AspectRatio, 1.0));
    // Blend the sampling scale from 1/Magnification to 1 across the ring
    // between the radii; smoothstep makes the change gentle at both ends.
    float t = smoothstep(InnerRadius, max(OuterRadius, InnerRadius + 0.0001), r);
    float scale = lerp(1.0 / Magnification, 1.0, t);
    return tex2D(input, Center + (uv - Center) * scale);
}
