/// <class>BurnTransitionEffect</class>
/// <description>The input burns away from a noisy glowing edge, and the second picture is behind it.</description>
/// <profile>ps_3_0</profile>
// ps_3_0: two octaves of value noise (two four-lane hashes, some 30 slots each, and their
// interpolation) are beyond ps_2_0's 64 arithmetic instruction slots.

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Colour of the glowing embers at the burning edge.</summary>
/// <defaultValue>#FFFF7A1A</defaultValue>
float4 EmberColor : register(c1);

/// <summary>Width of the glowing edge.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>0.3</maxValue>
/// <defaultValue>0.08</defaultValue>
float EdgeWidth : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float4 mod1021(float4 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float4 scramble(float4 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// The values of four whole-numbered cells at once, one per lane (x and y hold their coordinates).
float4 hash4(float4 x, float4 y) { return scramble(mod1021(scramble(mod1021(x)) + y)) * (1.0 / 1021.0); }

float Noise(float2 p)
{
    float2 i = floor(p);
    float2 f = frac(p);
    f = f * f * (3 - 2 * f);
    // The corners i, i + (1, 0), i + (0, 1), i + (1, 1) as the lanes x, y, z, w.
    float4 h = hash4(i.x + float4(0, 1, 0, 1), i.y + float4(0, 0, 1, 1));
    return lerp(lerp(h.x, h.y, f.x), lerp(h.z, h.w, f.x), f.y);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Burns from the bottom-left corner, the edge roughened by two octaves of noise.
    float n = Noise(uv * 8) * 0.65 + Noise(uv * 23) * 0.35;
    float field = (uv.x + (1 - uv.y)) * 0.35 + n * 0.3;
    // field runs from 0 to 1; the edge starts and ends a glow's width outside that range, so
    // that no embers show at Progress 0 or 1.
    float edge = lerp(-EdgeWidth, 1 + EdgeWidth, Progress);
    float burnt = step(field, edge - EdgeWidth * 0.5);
    float glow = saturate(1 - abs(field - edge) / EdgeWidth);
    float4 c = lerp(tex2D(input, uv), tex2D(Texture2, uv), burnt);
    float3 ember = EmberColor.rgb * EmberColor.a * glow * (1 - burnt);
    // Premultiplied: the embers' light may not push a channel above alpha.
    return float4(min(c.rgb * (1 - glow * 0.6) + ember * c.a, c.a), c.a);
}
