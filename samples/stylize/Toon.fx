/// <class>ToonEffect</class>
/// <description>A cartoon look: colours flattened into a few bands and dark ink outlines drawn along the edges.</description>
/// <profile>ps_3_0</profile>

/// <summary>Number of colour levels per channel.</summary>
/// <minValue>2</minValue>
/// <maxValue>12</maxValue>
/// <defaultValue>4</defaultValue>
float Levels : register(c0);

/// <summary>Edge strength above which an ink line is drawn.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.35</defaultValue>
float EdgeThreshold : register(c1);

/// <summary>Colour of the ink lines.</summary>
/// <defaultValue>#FF000000</defaultValue>
float4 InkColor : register(c2);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c3);

sampler2D input : register(s0);

float luma_at(float2 uv)
{
    return dot(tex2D(input, uv).rgb, float3(0.299, 0.587, 0.114));
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    // Sobel edge strength of the brightness.
    float tl = luma_at(uv - px);
    float tr = luma_at(uv + float2(px.x, -px.y));
    float bl = luma_at(uv + float2(-px.x, px.y));
    float br = luma_at(uv + px);
    float gx = tr + br - tl - bl + 2.0 * (luma_at(uv + float2(px.x, 0)) - luma_at(uv - float2(px.x, 0)));
    float gy = bl + br - tl - tr + 2.0 * (luma_at(uv + float2(0, px.y)) - luma_at(uv - float2(0, px.y)));
    float edge = smoothstep(EdgeThreshold, EdgeThreshold * 1.3 + 0.01, sqrt(gx * gx + gy * gy));

    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // Flat colour: round each channel to the nearest level.
    float steps = max(Levels - 1.0, 1.0);
    rgb = floor(rgb * steps + 0.5) / steps;
    rgb = lerp(rgb, InkColor.rgb, edge * InkColor.a);
    return float4(rgb * c.a, c.a);
}
