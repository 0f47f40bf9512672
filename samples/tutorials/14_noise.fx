// Profile: ps_3_0
/// <class>Lesson14FilmGrainEffect</class>
/// <description>Lesson 14: noise. Adds animated film grain made from a hash function and value noise.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 14 - Noise
// ---------------------------------------------------------------------------------------------
// Shaders have no random() function: the same inputs always give the same output. What they
// can do is *hash* a position into a number that looks random: frac(sin(x) * big number)
// scrambles x so thoroughly that neighbouring inputs give unrelated outputs. That is "white
// noise" - every pixel independent, like TV static.
//
// Natural textures (clouds, grain clumps, marble) need smoother noise. *Value noise* hashes
// only the corners of a grid and blends between them with a smooth curve; adding a few
// layers ("octaves") at double the frequency and half the strength gives fractal noise.
// Hashes are expensive: sin() alone is a macro of about eight instruction slots in ps_2_0, so
// one hash costs some 14 and the five this shader uses would not fit in ps_2_0's 64. That is
// why the first line asks for ps_3_0 (lesson 15 says more). In ps_2_0, read a noise *texture*
// instead (lesson 13's idea): one texture read instead of five hashes.
// ---------------------------------------------------------------------------------------------

/// <summary>Strength of the grain.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.12</defaultValue>
float Amount : register(c0);

/// <summary>Size of the grain clumps (grid cells across the picture).</summary>
/// <minValue>10</minValue>
/// <maxValue>600</maxValue>
/// <defaultValue>220</defaultValue>
float Cells : register(c1);

/// <summary>Changes the pattern; animate it to make the grain dance.</summary>
/// <minValue>0</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>0</defaultValue>
float Seed : register(c2);

sampler2D input : register(s0);

float Hash(float2 p)
{
    return frac(sin(dot(p, float2(12.9898, 78.233)) + Seed) * 43758.5453);
}

float ValueNoise(float2 p)
{
    float2 cell = floor(p);
    float2 f = frac(p);
    // Smooth curve 3f^2 - 2f^3 hides the grid: its slope is zero at the cell edges.
    f = f * f * (3 - 2 * f);
    float a = Hash(cell);
    float b = Hash(cell + float2(1, 0));
    float c = Hash(cell + float2(0, 1));
    float d = Hash(cell + float2(1, 1));
    return lerp(lerp(a, b, f.x), lerp(c, d, f.x), f.y);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 color = tex2D(input, uv);
    float grain = ValueNoise(uv * Cells) * 0.7 + Hash(uv * 997) * 0.3 - 0.5;
    // Grain is light, so it scales with alpha (premultiplied); clamp to the valid range.
    color.rgb = clamp(color.rgb + grain * Amount * color.a, 0, color.a);
    return color;
}
