/// <class>CrumbleTransitionEffect</class>
/// <description>The input crumbles into tiles that fall away, each at its own moment, uncovering the second picture.</description>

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
/// <maxValue>64</maxValue>
/// <defaultValue>16</defaultValue>
float Tiles : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Two independent values in [0, 1) per cell: the second lane starts from a salted x.
float2 Hash2(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float2(0.0, 101.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 cell = floor(uv * Tiles);
    // Each tile starts to fall at its own time in the first 60% of the transition.
    float2 random = Hash2(cell);
    float start = random.x * 0.6;
    float t = saturate((Progress - start) / 0.4);
    // Falling: the tile's content moves down (we look further up) and drifts sideways.
    float drift = (random.y - 0.5) * 0.3;
    float2 q = uv - float2(drift * t, 1.5 * t * t);
    // Only the tile's own content: outside its cell the falling tile has nothing to show.
    float2 local = q * Tiles - cell;
    float2 inTile = step(0, local) * step(local, 1);
    float covered = inTile.x * inTile.y * (1 - t * t);
    float4 tile = tex2D(input, q);
    return lerp(tex2D(Texture2, uv), tile, covered);
}
