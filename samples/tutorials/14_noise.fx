/// <class>Lesson14FilmGrainEffect</class>
/// <description>Lesson 14: noise. Adds animated film grain made from a hash function and value noise.</description>
/// <profile>ps_3_0</profile>

// ---------------------------------------------------------------------------------------------
// Lesson 14 - Noise
// ---------------------------------------------------------------------------------------------
// Shaders have no random() function: the same inputs always give the same output. What they
// can do is *hash* a position into a number that looks random. Put the position on a grid
// first (floor gives each cell whole-numbered coordinates), then scramble the whole numbers:
// scramble(x) below is (77 x^2 + x) mod 1021, a whole number again, and the chain "scramble x,
// add y, scramble again, add the seed, scramble again" mixes them so that neighbouring cells get
// unrelated values. That is "white noise" - every cell independent, like TV static.
// Every value on the way is a whole number below 2^21, which a float holds exactly, so every
// GPU draws the same noise. The popular frac(sin(x) * 43758.5453) does not: it magnifies the
// last bits of sin(x), which differ between GPUs, so each one draws a different pattern.
//
// Natural textures (clouds, grain clumps, marble) need smoother noise. *Value noise* hashes
// only the corners of a grid and blends between them with a smooth curve; adding a few
// layers ("octaves") at double the frequency and half the strength gives fractal noise.
// Hashes are expensive: one costs some 45 instruction slots in ps_2_0, so the five this shader
// uses would not fit in ps_2_0's 64 (not even two would). That is
// why its <profile> tag asks for ps_3_0 (lesson 15 says more). In ps_2_0, read a noise *texture*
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

/// <summary>Changes the pattern (its whole part counts); animate it to make the grain dance.</summary>
/// <minValue>0</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>0</defaultValue>
float Seed : register(c2);

sampler2D input : register(s0);

// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float mod1021(float x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500.
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
// A value in [0, 1) per whole-numbered cell and whole seed.
float Hash(float2 cell)
{
    float h = scramble(mod1021(cell.x));
    h = scramble(mod1021(h + cell.y));
    h = scramble(mod1021(h + floor(Seed)));
    return h / 1021.0;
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
    // Fine grain: one hash per cell of a 997 x 997 grid, about a pixel each.
    float grain = ValueNoise(uv * Cells) * 0.7 + Hash(floor(uv * 997)) * 0.3 - 0.5;
    // Grain is light, so it scales with alpha (premultiplied); clamp to the valid range.
    color.rgb = clamp(color.rgb + grain * Amount * color.a, 0, color.a);
    return color;
}
