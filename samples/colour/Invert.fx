/// <class>InvertEffect</class>
/// <description>Turns the picture into its colour negative.</description>

/// <summary>Blend between the original (0) and the negative (1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // In premultiplied terms the negative of rgb*a is a - rgb*a = (1 - rgb) * a,
    // so transparent pixels stay black and transparent.
    c.rgb = lerp(c.rgb, c.a - c.rgb, Amount);
    return c;
}
