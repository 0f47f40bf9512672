/// <class>PinchEffect</class>
/// <description>Pulls the picture in towards a point, as if the surface were pinched and drawn backwards.</description>

/// <summary>Centre of the pinch.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the pinched area, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.4</defaultValue>
float Radius : register(c1);

/// <summary>How strongly the centre is pulled in (0 no change, 1 strong).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Strength : register(c2);

/// <summary>Width / height of the element, so the pinch is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    float r = saturate(length(d) / Radius);
    // The sample radius grows faster than r near the centre, so a large area
    // is squeezed into a small one. sin() gives a smooth bump that is 0 at
    // the centre and the rim, so both join without a seam.
    float push = Strength * sin(r * 3.14159265);
    // The 0.3 keeps the map monotonic (no fold-over) for any Strength up to 1.
    float scale = 1.0 + push * 0.3;
    return tex2D(input, Center + d * scale / float2(AspectRatio, 1.0));
}
