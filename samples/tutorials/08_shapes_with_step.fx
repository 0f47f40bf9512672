/// <class>Lesson08SpotlightEffect</class>
/// <description>Lesson 8: shapes without if. A spotlight circle and stripes drawn with step and smoothstep.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 8 - Shapes with step and smoothstep
// ---------------------------------------------------------------------------------------------
// In ps_2_0 there are no real branches: for `if (a) x = 1; else x = 2;` the compiler computes
// both sides and picks one. So shaders usually describe shapes with functions instead:
//   step(edge, x)            0 when x < edge, 1 otherwise: a hard edge.
//   smoothstep(e0, e1, x)    0 below e0, 1 above e1, an S-shaped ramp between: a soft edge
//                            that does not show jagged pixels ("anti-aliased").
// Multiplying such masks intersects shapes, 1 - mask inverts one, max() unites two, and
// lerp(a, b, mask) paints b inside the shape and a outside.
// ---------------------------------------------------------------------------------------------

/// <summary>Centre of the spotlight.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.45,0.45</defaultValue>
float2 Center : register(c0);

/// <summary>Radius of the spotlight.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Radius : register(c1);

/// <summary>Width of the spotlight's soft edge.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.3</maxValue>
/// <defaultValue>0.04</defaultValue>
float Edge : register(c2);

/// <summary>Number of dark stripes across the unlit part.</summary>
/// <minValue>0</minValue>
/// <maxValue>50</maxValue>
/// <defaultValue>12</defaultValue>
float Stripes : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);

    // 1 inside the circle, 0 outside, with a soft rim of width Edge.
    // smoothstep's two edges must differ (equal ones would divide by zero), hence the max().
    float inside = 1 - smoothstep(Radius - max(Edge, 0.0001), Radius, distance(uv, Center));

    // frac() keeps the fractional part, so frac(uv.x * Stripes) runs 0..1 once per stripe;
    // step() turns that ramp into a hard on/off pattern, half on, half off.
    float stripe = step(0.5, frac((uv.x + uv.y) * Stripes));

    // Outside the light: darker, and darker still on the stripes.
    float shade = lerp(0.25 - 0.1 * stripe, 1, inside);
    return float4(c.rgb * shade, c.a);
}
