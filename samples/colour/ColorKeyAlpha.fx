/// <class>ColorKeyAlphaEffect</class>
/// <description>Makes one colour transparent, like a green-screen key; colours near it become partly transparent.</description>

/// <summary>The colour that becomes transparent.</summary>
/// <defaultValue>#FF30A040</defaultValue>
float4 KeyColor : register(c0);

/// <summary>RGB distance from the key colour within which pixels are fully removed.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Tolerance : register(c1);

/// <summary>Extra distance over which pixels fade from transparent back to opaque.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.15</defaultValue>
float Feather : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float d = distance(rgb, KeyColor.rgb);
    float keep = saturate((d - Tolerance) / max(Feather, 0.0001));
    // Premultiplied output: scaling all four channels by 'keep' fades the pixel.
    return c * keep;
}
