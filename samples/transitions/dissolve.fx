// Profile: ps_3_0
/// <class>DissolveTransitionEffect</class>
/// <description>Dissolves the input into the second picture grain by grain, driven by noise.</description>
// ps_3_0: five sin-based hashes cost about 14 instruction slots each in ps_2_0, more than
// its 64 arithmetic slots allow.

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

// Value noise: a random value per lattice point, smoothly interpolated, so grains clump into
// irregular patches instead of salt and pepper.
float Hash(float2 p)
{
    return frac(sin(dot(p, float2(127.1, 311.7))) * 43758.5453);
}

float Noise(float2 p)
{
    float2 i = floor(p);
    float2 f = frac(p);
    f = f * f * (3 - 2 * f);
    float a = Hash(i);
    float b = Hash(i + float2(1, 0));
    float c = Hash(i + float2(0, 1));
    float d = Hash(i + float2(1, 1));
    return lerp(lerp(a, b, f.x), lerp(c, d, f.x), f.y);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float n = Noise(uv * Grains * 0.25) * 0.7 + Hash(floor(uv * Grains)) * 0.3;
    // Spread the threshold so Progress 0 and 1 are fully one picture even with a soft band.
    float edge = Progress * (1 + Softness) - Softness;
    float t = smoothstep(edge, edge + Softness + 0.0001, n);
    return lerp(tex2D(Texture2, uv), tex2D(input, uv), t);
}
