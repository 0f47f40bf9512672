/// <class>DissolveTransitionEffect</class>
/// <description>Dissolves the input into the second picture grain by grain, driven by noise.</description>
/// <profile>ps_3_0</profile>
// ps_3_0: the value noise and the per-grain hash (two hashes of some 30 slots each in ps_2_0,
// plus the interpolation) do not fit ps_2_0's 64 arithmetic slots.

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Grains across the picture.</summary>
/// <minValue>8</minValue>
/// <maxValue>512</maxValue>
/// <defaultValue>160</defaultValue>
float Grains : register(c1);

/// <summary>Width of the soft band between dissolved and kept grains (0 = hard).</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.05</defaultValue>
float Softness : register(c2);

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

// Value noise: a random value per lattice point, smoothly interpolated, so grains clump into
// irregular patches instead of salt and pepper.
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
    float2 grain = floor(uv * Grains);
    float n = Noise(uv * Grains * 0.25) * 0.7 + hash4(grain.x, grain.y).x * 0.3;
    // Spread the threshold so Progress 0 and 1 are fully one picture even with a soft band.
    float edge = Progress * (1 + Softness) - Softness;
    float t = smoothstep(edge, edge + Softness + 0.0001, n);
    return lerp(tex2D(Texture2, uv), tex2D(input, uv), t);
}
