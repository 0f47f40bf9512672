/// <class>BandsEffect</class>
/// <description>Slices the picture into horizontal strips and slides each one sideways by its own amount, like a glitching video signal.</description>

/// <summary>Number of strips down the element.</summary>
/// <minValue>1</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>12</defaultValue>
float BandCount : register(c0);

/// <summary>Largest sideways shift, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.04</defaultValue>
float Offset : register(c1);

/// <summary>Seed of the pattern (its whole part counts); animate it to make the strips jump.</summary>
/// <minValue>0</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>3</defaultValue>
float Seed : register(c2);

sampler2D input : register(s0);

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float mod1021(float x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
// A value in [0, 1) per whole-numbered cell.
float hash(float2 cell) { return scramble(mod1021(scramble(mod1021(cell.x)) + cell.y)) * (1.0 / 1021.0); }

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float band = floor(uv.y * BandCount);
    // A pseudo-random number in [-1, 1) per band and whole seed.
    float r = hash(float2(band, floor(Seed))) * 2.0 - 1.0;
    return tex2D(input, uv + float2(r * Offset, 0.0));
}
