/// <class>GrayscaleAverageEffect</class>
/// <description>Converts the picture to grey by averaging red, green and blue equally; flatter than a luma mix, blues look lighter.</description>

/// <summary>How far to go from the original colour (0) to full grey (1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // The mean is linear, so premultiplied colour is fine as it is.
    float4 c = tex2D(input, uv);
    float grey = dot(c.rgb, float3(1.0, 1.0, 1.0) / 3.0);
    c.rgb = lerp(c.rgb, grey.xxx, Amount);
    return c;
}
