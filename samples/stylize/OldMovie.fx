// Profile: ps_3_0
/// <class>OldMovieEffect</class>
/// <description>Makes the picture look like a worn film print: sepia, flickering exposure, vertical scratches, dust and dark corners; animate Time.</description>

/// <summary>Animation time in seconds; the scratches and flicker change with it.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>2.3</defaultValue>
float Time : register(c0);

/// <summary>How many scratches run down the frame.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.6</defaultValue>
float ScratchAmount : register(c1);

/// <summary>Strength of the exposure flicker.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.12</defaultValue>
float Flicker : register(c2);

/// <summary>Amount of dust specks and grain.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.4</defaultValue>
float Dust : register(c3);

/// <summary>Darkening of the corners.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.6</defaultValue>
float Vignette : register(c4);

sampler2D input : register(s0);

// Pseudo-random number in [0, 1) from a 2D seed, without sine: scrambling
// with fractional parts keeps it stable for large seeds.
float hash(float2 p)
{
    p = frac(p * float2(0.1031, 0.1137));
    p += dot(p, p.yx + 19.19);
    return frac((p.x + p.y) * p.x);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // A new frame 18 times a second; everything random is per frame.
    float frame = floor(Time * 18.0);
    // Gate weave: the whole frame jumps a little each frame.
    float2 weave = (float2(hash(float2(frame, 1.0)), hash(float2(frame, 2.0))) - 0.5) * 0.004;
    float4 c = tex2D(input, uv + weave);
    float3 rgb = c.rgb / max(c.a, 0.0001);

    float grey = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = grey * float3(1.07, 0.95, 0.78);
    rgb *= 1.0 + (hash(float2(frame, 3.0)) - 0.5) * 2.0 * Flicker;

    // Scratches: up to three thin bright or dark vertical lines per frame,
    // each at a random x and present only if its coin toss allows.
    for (int i = 0; i < 3; i++)
    {
        float2 seed = float2(frame, 10.0 + i);
        float x = hash(seed);
        float present = step(hash(seed + 7.0), ScratchAmount);
        float width = 0.0015 + 0.002 * hash(seed + 3.0);
        float line_mask = 1.0 - smoothstep(0.0, width, abs(uv.x - x));
        rgb = lerp(rgb, float3(0.9, 0.85, 0.75) * (0.4 + hash(seed + 5.0)), line_mask * present);
    }

    // Dust and grain: a few dark specks on a coarse grid plus fine noise.
    float speck = step(1.0 - 0.02 * Dust, hash(floor(uv * 160.0) + frame * 3.1));
    rgb *= 1.0 - speck * 0.8;
    rgb += (hash(uv * 977.0 + frame) - 0.5) * 0.15 * Dust;

    float2 d = uv - 0.5;
    rgb *= 1.0 - Vignette * smoothstep(0.2, 0.75, length(d));
    rgb = saturate(rgb);
    return float4(rgb * c.a, c.a);
}
