/// <class>Lesson06PremultipliedInvertEffect</class>
/// <description>Lesson 6: premultiplied alpha. Inverts the input's colours correctly even where it is transparent.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 6 - Premultiplied alpha
// ---------------------------------------------------------------------------------------------
// WPF keeps every colour premultiplied: (r*a, g*a, b*a, a). It does so because compositing
// then becomes one multiply-add per pixel ("result = top + (1 - top.a) * bottom") and because
// filtering premultiplied colours does not smear the colour of invisible pixels into visible
// ones. For shaders it has one consequence: many formulas are written for *straight* colours
// and give wrong results on premultiplied ones.
//
// Take inversion. Naively `1 - c.rgb`: a fully transparent pixel (0, 0, 0, 0) becomes
// (1, 1, 1, 0) - a colour brighter than its alpha allows, which WPF draws as a glowing white
// halo. The fix is always the same three steps:
//   1. un-premultiply:   straight = c.rgb / c.a     (guard against dividing by zero)
//   2. apply the formula to the straight colour
//   3. re-premultiply:   result.rgb = formula * c.a
// For inversion it simplifies to c.a - c.rgb, but the three-step form works for any formula.
//
// Formulas that are linear and leave alpha alone (tinting by multiplying, mixing two
// premultiplied colours with lerp, channel swaps) work on premultiplied colours directly.
// ---------------------------------------------------------------------------------------------

/// <summary>How much of the inversion is applied.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);

    // 1. Un-premultiply. max() keeps us from dividing by zero where alpha is 0 (rgb is 0 there
    //    too, so the straight colour just comes out black, which is harmless).
    float3 straight = c.rgb / max(c.a, 0.0001);

    // 2. The formula, on the straight colour.
    float3 inverted = lerp(straight, 1 - straight, Amount);

    // 3. Re-premultiply, keep alpha as it was.
    return float4(inverted * c.a, c.a);
}
