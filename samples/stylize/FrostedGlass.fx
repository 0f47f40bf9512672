// Profile: ps_2_0
/// <class>FrostedGlassEffect</class>
/// <description>The picture seen through frosted glass: every pixel shows a randomly displaced neighbour, blurring it into a fine speckle.</description>

/// <summary>How far the glass scatters the view, in pixels of the input.</summary>
/// <minValue>0</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>4</defaultValue>
float Scatter : register(c0);

/// <summary>Whitish haze added by the glass.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.15</defaultValue>
float Haze : register(c1);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    // Two different scrambled sines give an independent x and y jitter per pixel.
    float2 cell = floor(uv * InputSize);
    float2 jitter = frac(sin(float2(dot(cell, float2(12.9898, 78.233)), dot(cell, float2(39.346, 11.135)))) * 43758.5453) - 0.5;
    float4 a = tex2D(input, uv + jitter * Scatter * px);
    float4 b = tex2D(input, uv - jitter.yx * Scatter * px);
    float4 c = (a + b) * 0.5;
    // Haze: lift towards white, within the pixel's coverage.
    c.rgb = lerp(c.rgb, c.aaa, Haze);
    return c;
}
