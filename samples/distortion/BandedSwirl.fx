/// <class>BandedSwirlEffect</class>
/// <description>Concentric rings around a point, each rotated by its own amount, like the rings of a combination lock turned out of line.</description>

/// <summary>Centre of the rings.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Number of rings per unit of distance (element height).</summary>
/// <minValue>1</minValue>
/// <maxValue>40</maxValue>
/// <defaultValue>8</defaultValue>
float Bands : register(c1);

/// <summary>Rotation step between neighbouring rings, in radians.</summary>
/// <minValue>-1.5</minValue>
/// <maxValue>1.5</maxValue>
/// <defaultValue>0.35</defaultValue>
float Strength : register(c2);

/// <summary>Width / height of the element, so the rings are round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float ring = floor(length(d) * Bands);
    // Alternate the direction ring by ring: frac(ring / 2) is 0 or 0.5.
    float direction = 1.0 - 4.0 * frac(ring * 0.5);
    float angle = Strength * direction * (ring + 1.0) * 0.5;
    float s;
    float c;
    sincos(angle, s, c);
    d = float2(d.x * c - d.y * s, d.x * s + d.y * c);
    return tex2D(input, Center + d / float2(AspectRatio, 1.0));
}
