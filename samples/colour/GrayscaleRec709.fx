/// <class>GrayscaleRec709Effect</class>
/// <description>Converts the picture to grey with the Rec. 709 (HDTV/sRGB) luma weights, which favour green more than Rec. 601.</description>

/// <summary>How far to go from the original colour (0) to full grey (1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Linear in the colour, so premultiplied input can be used as it is.
    float4 c = tex2D(input, uv);
    float luma = dot(c.rgb, float3(0.2126, 0.7152, 0.0722));
    c.rgb = lerp(c.rgb, luma.xxx, Amount);
    return c;
}
