// Profile: ps_3_0
/// <class>BurnTransitionEffect</class>
/// <description>The input burns away from a noisy glowing edge, and the second picture is behind it.</description>
// ps_3_0: two octaves of value noise (eight sin-based hashes) are far beyond ps_2_0's 64
// arithmetic instruction slots.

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

float Hash(float2 p)
{
    return frac(sin(dot(p, float2(95.3, 157.9))) * 43758.5453);
}

float Noise(float2 p)
{
    float2 i = floor(p);
    float2 f = frac(p);
    f = f * f * (3 - 2 * f);
    return lerp(lerp(Hash(i), Hash(i + float2(1, 0)), f.x),
                lerp(Hash(i + float2(0, 1)), Hash(i + float2(1, 1)), f.x), f.y);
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
