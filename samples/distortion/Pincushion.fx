/// <class>PincushionEffect</class>
/// <description>Pinches straight lines inwards like a telephoto lens; with matching settings it also corrects the bulge of a barrel-distorted photo.</description>

/// <summary>Centre of the lens.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Strength of the correction: the k1 of the barrel distortion being undone.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.35</defaultValue>
float Strength : register(c1);

/// <summary>Zoom applied after correcting (below 1 shows the whole stretched border).</summary>
/// <minValue>0.5</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float Zoom : register(c2);

/// <summary>Width / height of the element, so the distortion is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float r2 = dot(d, d);
    // Dividing by (1 + k r^2) is the first-order inverse of the barrel model
    // r (1 + k r^2): the edges are stretched instead of squeezed.
    d = d / ((1.0 + Strength * r2) * Zoom);
    return tex2D(input, Center + d / float2(AspectRatio, 1.0));
}
