/// <class>SobelEdgeEffect</class>
/// <description>Finds the edges of the picture with the Sobel operator and draws them bright on black, like a line drawing in negative.</description>

/// <summary>Gain applied to the edge strength.</summary>
/// <minValue>0</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>2</defaultValue>
float Strength : register(c0);

/// <summary>Colour of the edges.</summary>
/// <defaultValue>#FFFFFFFF</defaultValue>
float4 EdgeColor : register(c1);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c2);

sampler2D input : register(s0);

float lum(float2 uv)
{
    return dot(tex2D(input, uv).rgb, float3(0.299, 0.587, 0.114));
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    // The 3x3 neighbourhood (premultiplied luma, so transparent areas
    // count as black and the element's outline is an edge too).
    float tl = lum(uv + float2(-px.x, -px.y));
    float t  = lum(uv + float2(0, -px.y));
    float tr = lum(uv + float2(px.x, -px.y));
    float l  = lum(uv + float2(-px.x, 0));
    float r  = lum(uv + float2(px.x, 0));
    float bl = lum(uv + float2(-px.x, px.y));
    float b  = lum(uv + float2(0, px.y));
    float br = lum(uv + float2(px.x, px.y));
    // Sobel: a derivative across, smoothed (1 2 1) along, in each direction.
    float gx = (tr + 2.0 * r + br) - (tl + 2.0 * l + bl);
    float gy = (bl + 2.0 * b + br) - (tl + 2.0 * t + tr);
    float edge = saturate(sqrt(gx * gx + gy * gy) * Strength);
    float a = edge * EdgeColor.a;
    // Edges over black wherever the element is; an edge at the outline
    // stays visible even where the element itself is transparent.
    float coverage = max(tex2D(input, uv).a, a);
    return float4(EdgeColor.rgb * a, coverage);
}
