/// <class>UnsharpMaskEffect</class>
/// <description>The darkroom sharpening trick: subtracts a blurred copy to find the edges, then adds them back stronger.</description>

/// <summary>How much of the edge detail is added back.</summary>
/// <minValue>0</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.2</defaultValue>
float Amount : register(c0);

/// <summary>Radius of the blur that defines what counts as detail, in pixels of the input.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>2</defaultValue>
float BlurRadius : register(c1);

/// <summary>Differences smaller than this are left alone, so noise is not sharpened.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.2</maxValue>
/// <defaultValue>0.01</defaultValue>
float Threshold : register(c2);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 r = BlurRadius / InputSize;
    float4 c = tex2D(input, uv);
    // A small blur: the pixel, four neighbours and four diagonals.
    float4 blur = c;
    blur += tex2D(input, uv + float2( r.x, 0));
    blur += tex2D(input, uv + float2(-r.x, 0));
    blur += tex2D(input, uv + float2(0,  r.y));
    blur += tex2D(input, uv + float2(0, -r.y));
    blur += tex2D(input, uv + r * 0.7);
    blur += tex2D(input, uv - r * 0.7);
    blur += tex2D(input, uv + float2(r.x, -r.y) * 0.7);
    blur += tex2D(input, uv + float2(-r.x, r.y) * 0.7);
    blur /= 9.0;
    float4 detail = c - blur;
    // Soft threshold: ignore tiny differences, pass larger ones fully.
    float strength = smoothstep(Threshold, Threshold * 2.0 + 0.0001, abs(dot(detail.rgb, float3(0.299, 0.587, 0.114))));
    float4 result = c + detail * Amount * strength;
    result.a = c.a;
    result.rgb = clamp(result.rgb, 0.0, result.a);
    return result;
}
