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

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Two independent values in [0, 1) per cell: the second lane starts from a salted x.
float2 hash2(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float2(0.0, 101.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 px = 1.0 / InputSize;
    // Two hashes give an independent x and y jitter per pixel.
    float2 cell = floor(uv * InputSize);
    float2 jitter = hash2(cell) - 0.5;
    float4 a = tex2D(input, uv + jitter * Scatter * px);
    float4 b = tex2D(input, uv - jitter.yx * Scatter * px);
    float4 c = (a + b) * 0.5;
    // Haze: lift towards white, within the pixel's coverage.
    c.rgb = lerp(c.rgb, c.aaa, Haze);
    return c;
}
