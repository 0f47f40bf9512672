/// <class>Lesson02SolidColorEffect</class>
/// <description>Lesson 2: colours are four numbers. This shader ignores its input and paints a fixed colour, keeping the input's shape.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 2 - Colours
// ---------------------------------------------------------------------------------------------
// A colour in a shader is a float4: red, green, blue and alpha (opacity), each from 0 to 1.
// Not 0..255 as in a colour picker: 0.5 is "half", 1 is "full". So
//     float4(1, 0, 0, 1)        opaque red
//     float4(1, 1, 1, 1)        opaque white
//     float4(0, 0, 0, 0)        fully transparent
// The components can be read by name: c.r, c.g, c.b, c.a (or c.x, c.y, c.z, c.w - the same
// slots under position names). Several at once is a *swizzle*: c.rgb is a float3 of the first
// three, c.bgr the same three in reverse order, c.rrr red three times. Lesson 3 plays with it.
//
// WPF hands shaders colours that are *premultiplied*: red, green and blue have already been
// multiplied by alpha. Half-transparent white arrives as (0.5, 0.5, 0.5, 0.5), not
// (1, 1, 1, 0.5). The colour we return must follow the same rule. Lesson 6 is all about this;
// for now, notice how this shader multiplies its colour by the input's alpha.
// ---------------------------------------------------------------------------------------------

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // We only want the input's alpha: where the element is, and how opaque it is there.
    float alpha = tex2D(input, uv).a;

    // A fixed orange. float3 is three floats; here we build it from literals.
    float3 orange = float3(1.0, 0.55, 0.1);

    // float4(float3, float) glues a colour and an alpha together. Multiplying the colour by
    // alpha premultiplies it, so transparent parts of the element stay transparent.
    return float4(orange * alpha, alpha);
}
