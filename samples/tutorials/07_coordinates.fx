/// <class>Lesson07VignetteEffect</class>
/// <description>Lesson 7: texture coordinates. Darkens the input towards its corners by measuring each pixel's distance from the centre.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 7 - Texture coordinates
// ---------------------------------------------------------------------------------------------
// The uv handed to main() is the pixel's position in the element, *normalised*: (0, 0) is
// the top-left corner, (1, 1) the bottom-right, whatever the element's size in pixels.
// u grows to the right, v grows downwards. Pixel centres sit half a pixel in: for a 100
// pixel wide element the first pixel's u is 0.005.
//
// Because coordinates are normalised, the same shader works at any size - but one unit of u
// and one unit of v are different lengths on a non-square element. Where shape matters
// (circles), correct for the aspect ratio; lesson 11 shows how.
//
// Here we compute the distance to the centre (0.5, 0.5) with the built-in distance(), and
// turn it into a darkening factor with smoothstep (lesson 8).
// ---------------------------------------------------------------------------------------------

/// <summary>Distance from the centre where darkening starts.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Radius : register(c0);

/// <summary>Distance over which the darkening fades in.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.45</defaultValue>
float Softness : register(c1);

/// <summary>Darkness of the corners (1 = black).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.8</defaultValue>
float Strength : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);

    // 0 at the centre, about 0.707 in the corners.
    float d = distance(uv, float2(0.5, 0.5));

    // 0 inside Radius, rising smoothly to 1 at Radius + Softness.
    float dark = smoothstep(Radius, Radius + Softness, d) * Strength;

    // Scaling only rgb darkens; scaling alpha too would fade the corners out instead.
    c.rgb *= 1 - dark;
    return c;
}
