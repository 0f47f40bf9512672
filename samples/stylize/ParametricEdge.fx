/// <class>ParametricEdgeEffect</class>
/// <description>Outlines the edges of the picture in a colour of your choice, with adjustable thickness and sensitivity, over the original or a flat background.</description>

/// <summary>Brightness difference below which nothing counts as an edge.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.12</defaultValue>
float Threshold : register(c0);

/// <summary>Thickness of the lines, in pixels of the input.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>6</maxValue>
/// <defaultValue>1.5</defaultValue>
float Thickness : register(c1);

/// <summary>Colour of the lines.</summary>
/// <defaultValue>#FF101010</defaultValue>
float4 EdgeColor : register(c2);

/// <summary>Colour behind the lines where the original is not shown.</summary>
/// <defaultValue>#FFFFFFFF</defaultValue>
float4 BackgroundColor : register(c3);

/// <summary>How much of the original picture shows instead of the background (0 to 1).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.6</defaultValue>
float OriginalAmount : register(c4);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c5);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = Thickness / InputSize;
    float4 c = tex2D(input, uv);
    const float3 luma = float3(0.299, 0.587, 0.114);
    // Largest brightness difference across the pixel in four directions:
    // cheaper than Sobel and the spacing sets the line thickness directly.
    float h = abs(dot(tex2D(input, uv + float2(px.x, 0)).rgb - tex2D(input, uv - float2(px.x, 0)).rgb, luma));
    float v = abs(dot(tex2D(input, uv + float2(0, px.y)).rgb - tex2D(input, uv - float2(0, px.y)).rgb, luma));
    float d1 = abs(dot(tex2D(input, uv + px).rgb - tex2D(input, uv - px).rgb, luma));
    float d2 = abs(dot(tex2D(input, uv + float2(px.x, -px.y)).rgb - tex2D(input, uv + float2(-px.x, px.y)).rgb, luma));
    float diff = max(max(h, v), max(d1, d2));
    float edge = smoothstep(Threshold, Threshold * 1.5 + 0.01, diff);

    float4 background = float4(BackgroundColor.rgb * BackgroundColor.a, BackgroundColor.a);
    float4 under = lerp(background, c, OriginalAmount);
    float4 line_colour = float4(EdgeColor.rgb * EdgeColor.a, EdgeColor.a);
    return lerp(under, line_colour, edge);
}
