/// <class>RotateCrumbleTransitionEffect</class>
/// <description>Tiles of the input spin and shrink away one after another, revealing the second picture.</description>
/// <profile>ps_3_0</profile>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Tiles across the picture.</summary>
/// <minValue>2</minValue>
/// <maxValue>40</maxValue>
/// <defaultValue>10</defaultValue>
float Tiles : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

// ps_3_0: the hash (some 30 slots) and the spinning tile's rotation take it past ps_2_0's 64
// arithmetic instruction slots.
// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Two independent values in [0, 1) per whole-numbered cell: the second lane starts from a salted x.
float2 Hash2(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float2(0.0, 101.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 cell = floor(uv * Tiles);
    float2 local = frac(uv * Tiles) - 0.5;
    float2 random = Hash2(cell);
    float start = random.x * 0.5;
    float t = saturate((Progress - start) / 0.5);
    // Spin the tile by up to a turn and a half (direction per tile) while it shrinks to nothing.
    float spin = (random.y > 0.5 ? 1 : -1) * t * 9.424778;
    float s, c;
    sincos(spin, s, c);
    float2 q = float2(local.x * c - local.y * s, local.x * s + local.y * c) / max(1 - t, 0.0001);
    float inside = step(abs(q.x), 0.5) * step(abs(q.y), 0.5);
    // Where the tile still covers the pixel, the old picture; elsewhere the new one.
    return lerp(tex2D(Texture2, uv), tex2D(input, (cell + q + 0.5) / Tiles), inside);
}
