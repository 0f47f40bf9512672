/// <class>SharpenEffect</class>
/// <description>Crispens fine detail with a small Laplacian kernel: each pixel is pushed away from the average of its four neighbours.</description>

/// <summary>Strength of the sharpening (0 leaves the picture alone).</summary>
/// <minValue>0</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>0.8</defaultValue>
float Amount : register(c0);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    float4 c = tex2D(input, uv);
    float4 around = tex2D(input, uv + float2(px.x, 0)) + tex2D(input, uv - float2(px.x, 0))
                  + tex2D(input, uv + float2(0, px.y)) + tex2D(input, uv - float2(0, px.y));
    // c + Amount * (c - mean of neighbours): the kernel sums to 1, so flat
    // areas are unchanged.
    float4 result = c + (4.0 * c - around) * (Amount * 0.25);
    result.a = c.a;
    result.rgb = clamp(result.rgb, 0.0, result.a);
    return result;
}
