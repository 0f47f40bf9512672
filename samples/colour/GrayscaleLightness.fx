/// <class>GrayscaleLightnessEffect</class>
/// <description>Converts the picture to grey with the HSL lightness, the midpoint of the strongest and weakest channel; saturated colours stay mid-grey.</description>

/// <summary>How far to go from the original colour (0) to full grey (1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // max and min scale with alpha too, so (max + min) / 2 of premultiplied
    // colour is the premultiplied lightness.
    float4 c = tex2D(input, uv);
    float hi = max(c.r, max(c.g, c.b));
    float lo = min(c.r, min(c.g, c.b));
    float grey = 0.5 * (hi + lo);
    c.rgb = lerp(c.rgb, grey.xxx, Amount);
    return c;
}
