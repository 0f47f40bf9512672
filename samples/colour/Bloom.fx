/// <class>BloomEffect</class>
/// <description>Makes bright areas glow and bleed into their surroundings, like an over-exposed lens.</description>

/// <summary>Brightness above which the picture starts to glow.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.99</maxValue>
/// <defaultValue>0.5</defaultValue>
float Threshold : register(c0);

/// <summary>Strength of the glow added on top.</summary>
/// <minValue>0</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.2</defaultValue>
float BloomIntensity : register(c1);

/// <summary>Radius of the glow in uv units (fraction of the element's width and height).</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.015</defaultValue>
float Radius : register(c2);

/// <summary>Strength of the original picture under the glow.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.9</defaultValue>
float BaseIntensity : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 base = tex2D(input, uv);
    // A cheap blur: two rings of eight taps (the inner one rotated by half a
    // step) around the pixel. Thresholding the blurred colour rather than each
    // tap keeps the shader small enough for ps_2_0 and still looks like a glow.
    float4 sum = 0;
    sum += tex2D(input, uv + float2( 1.0,  0.0) * Radius);
    sum += tex2D(input, uv + float2(-1.0,  0.0) * Radius);
    sum += tex2D(input, uv + float2( 0.0,  1.0) * Radius);
    sum += tex2D(input, uv + float2( 0.0, -1.0) * Radius);
    sum += tex2D(input, uv + float2( 0.7,  0.7) * Radius);
    sum += tex2D(input, uv + float2(-0.7,  0.7) * Radius);
    sum += tex2D(input, uv + float2( 0.7, -0.7) * Radius);
    sum += tex2D(input, uv + float2(-0.7, -0.7) * Radius);
    sum += tex2D(input, uv + float2( 0.46,  0.19) * Radius);
    sum += tex2D(input, uv + float2(-0.46, -0.19) * Radius);
    sum += tex2D(input, uv + float2(-0.19,  0.46) * Radius);
    sum += tex2D(input, uv + float2( 0.19, -0.46) * Radius);
    float4 blurred = sum / 12.0;
    float3 glow = saturate((blurred.rgb / max(blurred.a, 0.0001) - Threshold) / (1.0 - Threshold));
    // Add in premultiplied space. The glow may spill past the element's
    // edge, so the alpha grows to cover the brightest added channel and the
    // result stays a valid premultiplied colour (rgb <= a).
    float3 rgb = base.rgb * BaseIntensity + glow * blurred.a * BloomIntensity;
    float4 result;
    result.a = saturate(max(base.a, max(rgb.r, max(rgb.g, rgb.b))));
    result.rgb = min(rgb, result.a);
    return result;
}
