/// <class>BarrelDistortionEffect</class>
/// <description>Bows straight lines outwards like a wide-angle or fisheye lens, using the polynomial radial lens model.</description>

/// <summary>Centre of the lens.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Second-order coefficient k1 (larger bends more).</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.35</defaultValue>
float K1 : register(c1);

/// <summary>Fourth-order coefficient k2 (bends the corners more than the edges).</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.1</defaultValue>
float K2 : register(c2);

/// <summary>Zoom applied after distorting (above 1 crops the bent border away).</summary>
/// <minValue>0.5</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1.15</defaultValue>
float Zoom : register(c3);

/// <summary>Width / height of the element, so the distortion is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float r2 = dot(d, d);
    // Radial model: a point at radius r shows what is at r (1 + k1 r^2 + k2 r^4).
    // Growing with r means the edges are squeezed: barrel distortion.
    float factor = 1.0 + K1 * r2 + K2 * r2 * r2;
    d = d * factor / Zoom;
    return tex2D(input, Center + d / float2(AspectRatio, 1.0));
}
