/// <class>ClothRippleEffect</class>
/// <description>Makes the input look like cloth rippling in the wind: a noise map becomes a height field that bends and shades the picture.</description>

// The noise map, read as a height field h(x, y) and drifting with Time, is differentiated by
// finite differences (two extra reads). The slope moves the picture (refraction-like) and,
// dotted with a light direction, shades the folds.

/// <summary>Phase of the ripples (animate it).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Time : register(c0);

/// <summary>How far the folds bend the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.03</defaultValue>
float Amplitude : register(c1);

/// <summary>Strength of the light and shadow on the folds.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float Shading : register(c2);

/// <summary>Size of the folds (higher = more, smaller folds).</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>0.8</defaultValue>
float Scale : register(c3);

sampler2D input : register(s0);
/// <summary>A smooth greyscale noise texture (value or Perlin noise, tiling).</summary>
sampler2D NoiseMap : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Stretch the noise sideways: folds in a flag run mostly vertically.
    float2 p = frac(float2(uv.x * 0.5, uv.y) * Scale + float2(Time, Time * 0.25));
    // Differences one texel of a 256-pixel map apart, scaled so that a typical fold of a
    // smooth noise texture has a slope of about 1.
    float texel = 1.0 / 256;
    float h = tex2D(NoiseMap, p).r;
    float hx = tex2D(NoiseMap, frac(p + float2(texel, 0))).r;
    float hy = tex2D(NoiseMap, frac(p + float2(0, texel))).r;
    float2 slope = float2(hx - h, hy - h) * 16;
    float4 c = tex2D(input, uv + slope * Amplitude);
    float light = 1 + dot(slope, float2(-0.6, -0.8)) * Shading * 0.5;
    // Lit folds may brighten, but a premultiplied channel never exceeds alpha.
    return float4(clamp(c.rgb * light, 0, c.a), c.a);
}
