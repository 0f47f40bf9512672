/// <class>GrayscaleRec601Effect</class>
/// <description>Converts the picture to grey with the Rec. 601 (NTSC/SDTV) luma weights, the classic television mix.</description>

/// <summary>How far to go from the original colour (0) to full grey (1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Amount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // A weighted sum is linear, so it works on premultiplied colour directly:
    // grey(rgb * a) == grey(rgb) * a, no unpremultiply needed.
    float4 c = tex2D(input, uv);
    float luma = dot(c.rgb, float3(0.299, 0.587, 0.114));
    c.rgb = lerp(c.rgb, luma.xxx, Amount);
    return c;
}
