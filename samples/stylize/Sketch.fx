/// <class>SketchEffect</class>
/// <description>Redraws the picture as a pencil sketch on paper: dark outlines where the brightness changes, diagonal hatching in the shadows.</description>

/// <summary>Darkness of the outlines.</summary>
/// <minValue>0</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>3</defaultValue>
float LineStrength : register(c0);

/// <summary>Strength of the hatching in dark areas.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Hatching : register(c1);

/// <summary>Distance between hatch lines, in pixels of the input.</summary>
/// <minValue>2</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>5</defaultValue>
float HatchSpacing : register(c2);

/// <summary>Colour of the paper.</summary>
/// <defaultValue>#FFF8F4EA</defaultValue>
float4 PaperColor : register(c3);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    const float3 luma = float3(0.299, 0.587, 0.114);
    float4 c = tex2D(input, uv);
    float l = dot(c.rgb / max(c.a, 0.0001), luma);
    // Outlines: gradient of the brightness from central differences.
    float gx = dot(tex2D(input, uv + float2(px.x, 0)).rgb - tex2D(input, uv - float2(px.x, 0)).rgb, luma);
    float gy = dot(tex2D(input, uv + float2(0, px.y)).rgb - tex2D(input, uv - float2(0, px.y)).rgb, luma);
    float outline = saturate(sqrt(gx * gx + gy * gy) * LineStrength);
    // Hatching: diagonal lines (x + y = const in pixels) that appear below
    // mid-brightness and widen as the picture gets darker, so shadows fill in
    // while light areas stay clean paper. Pixel centres sit at whole x + y, so
    // half a pixel more keeps every one of them off a line's edge (phase 0),
    // where rounding would decide between ink and paper.
    float2 pixel = uv * InputSize;
    float phase = frac((pixel.x + pixel.y + 0.5) / HatchSpacing);
    float ink_width = saturate(0.65 - l) * 0.8;
    float hatch = step(phase, ink_width) * Hatching;
    float pencil = saturate(1.0 - max(outline, hatch));
    float3 rgb = PaperColor.rgb * pencil;
    return float4(rgb * c.a, c.a);
}
