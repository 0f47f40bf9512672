/// <class>Lesson03SwizzleEffect</class>
/// <description>Lesson 3: reading the input and rearranging its channels with swizzles.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 3 - Reading the input, swizzles and vector maths
// ---------------------------------------------------------------------------------------------
// tex2D(sampler, position) returns the colour under `position`. Between pixel centres the
// hardware blends neighbouring texels (bilinear filtering), so any position is allowed.
//
// HLSL does arithmetic on whole vectors at once: a + b adds component by component, 2 * c
// doubles every component, and a swizzle can reorder or repeat components on the fly. This
// shader uses a swizzle to rotate the channels: red becomes green, green blue, blue red.
// Swapping channels never changes a pixel's alpha, and premultiplication survives any
// reordering (each channel was multiplied by the same alpha), so nothing needs fixing up.
// ---------------------------------------------------------------------------------------------

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);

    // c.brg is a float3 made of (blue, red, green): the new red is the old blue, and so on.
    // Writing to a swizzle works too: `c.rb = c.br;` would swap red and blue in place.
    float3 rotated = c.brg;

    // Assemble the result: the rotated colour and the original alpha.
    return float4(rotated, c.a);
}
