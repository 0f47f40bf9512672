/// <class>BulgeEffect</class>
/// <description>Pushes the picture outwards inside a circle, as if a ball were pressing up from behind the surface.</description>

/// <summary>Centre of the bulge.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the bulge, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.4</defaultValue>
float Radius : register(c1);

/// <summary>How much the centre is enlarged (0 no change, 1 strong).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.6</defaultValue>
float Strength : register(c2);

/// <summary>Width / height of the element, so the bulge is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float r = length(d) / Radius;
    // Inside the circle the sample radius is r^(1 + Strength) <= r: points
    // near the centre sample even nearer, which enlarges them. At r = 1 the
    // map is the identity, so the rim joins the untouched picture seamlessly.
    float scale = r < 1.0 ? pow(max(r, 0.0001), Strength) : 1.0;
    return tex2D(input, Center + d * scale / float2(AspectRatio, 1.0));
}
