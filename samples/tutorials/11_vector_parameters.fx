/// <class>Lesson11MagnifierEffect</class>
/// <description>Lesson 11: float2 and colour parameters. A round magnifying glass with a coloured rim, kept circular on any aspect ratio.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 11 - Vector parameters: Point, Size and Color
// ---------------------------------------------------------------------------------------------
// Parameters need not be single numbers. In the generated WPF class
//     float2  becomes a Point (or Size, or Vector with a <type> tag)
//     float3  becomes a Point3D (or Vector3D)
//     float4  becomes a Color (or Point4D)
// A Color arrives in the shader as (R, G, B, A) / 255 - *not* premultiplied, unlike the
// sampler colours - so premultiply it yourself before mixing it into the picture.
// For float2 and float4 parameters the <minValue>/<maxValue>/<defaultValue> tags take one
// value per component separated by commas ("0.5,0.5"), and colours take #AARRGGBB.
//
// The magnifier must be round on the screen, but uv runs 0..1 across both width and height.
// AspectRatio (width / height) stretches the x distances back to real proportions.
// ---------------------------------------------------------------------------------------------

/// <summary>Centre of the lens.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.6,0.45</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the lens, as a fraction of the height.</summary>
/// <minValue>0.02</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.22</defaultValue>
float Radius : register(c1);

/// <summary>Magnification inside the lens.</summary>
/// <minValue>1</minValue>
/// <maxValue>5</maxValue>
/// <defaultValue>2</defaultValue>
float Zoom : register(c2);

/// <summary>Width over height of the element, so the lens stays round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.333</defaultValue>
float AspectRatio : register(c3);

/// <summary>Colour of the lens's rim.</summary>
/// <defaultValue>#FF303848</defaultValue>
float4 RimColor : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv - Center;
    // Distances measured in "heights": x scaled by the aspect ratio.
    float d = length(float2(p.x * AspectRatio, p.y));

    float inside = step(d, Radius);
    // Inside the lens read closer to the centre: the picture appears Zoom times bigger.
    float2 q = Center + p / lerp(1, Zoom, inside);
    float4 c = tex2D(input, q);

    // A rim 1.5% of the height wide; the colour parameter is straight, so premultiply it.
    float rim = step(abs(d - Radius), 0.015);
    float4 rimColor = float4(RimColor.rgb * RimColor.a, RimColor.a);
    return lerp(c, rimColor, rim);
}
