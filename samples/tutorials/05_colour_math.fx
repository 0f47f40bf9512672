/// <class>Lesson05TintedGrayscaleEffect</class>
/// <description>Lesson 5: colour maths with dot, lerp and saturate. Turns the input grey, then tints it.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 5 - Colour maths: dot, lerp, saturate
// ---------------------------------------------------------------------------------------------
// Three built-in functions ("intrinsics") do most of the work in colour effects:
//   dot(a, b)      a.x*b.x + a.y*b.y + ...; with weights it gives a weighted sum in one go.
//                  Our eyes find green brightest and blue darkest, so perceived brightness
//                  (luma) weighs them differently: about 0.21 R + 0.72 G + 0.07 B.
//   lerp(a, b, t)  linear interpolation: a when t = 0, b when t = 1, in between otherwise.
//                  Perfect for "how much of the effect" sliders.
//   saturate(x)    clamps x to 0..1 (the name has nothing to do with colour saturation).
// They work on scalars and vectors alike, and they are single instructions (or close to it)
// on the GPU: cheaper than writing the maths out.
// ---------------------------------------------------------------------------------------------

/// <summary>How much of the effect is applied (0 = original picture).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

/// <summary>The colour the grey picture is tinted with (white = plain grey).</summary>
/// <defaultValue>#FFFFD9A0</defaultValue>
float4 Tint : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);

    // Luma of a premultiplied colour is itself premultiplied, which is what we want: the grey
    // we build below is then automatically premultiplied as well.
    float luma = dot(c.rgb, float3(0.2126, 0.7152, 0.0722));

    // Multiplying a grey by the tint colours it; float3 * float3 works channel by channel.
    float3 toned = luma * Tint.rgb;

    // Blend between the original and the toned version with the Amount slider.
    return float4(lerp(c.rgb, toned, Amount), c.a);
}
