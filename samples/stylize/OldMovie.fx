/// <class>OldMovieEffect</class>
/// <description>Makes the picture look like a worn film print: sepia, flickering exposure, vertical scratches, dust and dark corners; animate Time.</description>
/// <profile>ps_3_0</profile>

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

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float4 mod1021(float4 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
float mod1021(float x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float4 scramble(float4 x) { return mod1021(mod1021(x * 77.0) * x + x); }
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
// The values of four whole-numbered cells at once, one per lane (x and y hold their coordinates).
float4 hash4(float4 x, float4 y) { return scramble(mod1021(scramble(mod1021(x)) + y)) * (1.0 / 1021.0); }
// A value in [0, 1) per whole-numbered cell and frame. The cell's x and the frame are scrambled
// side by side, in one vector; both then offset the row that is scrambled again, so each frame
// is the pattern shifted far away, which white noise does not show.
float hash(float2 cell, float frame)
{
    float2 s = scramble(mod1021(float2(cell.x, frame)));
    return scramble(mod1021(s.x + s.y + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // A new frame 18 times a second; everything random is per frame.
    float frame = floor(Time * 18.0);
    // Gate weave: the whole frame jumps a little each frame.
    // Four numbers per frame: the weave's x and y, the flicker (and one spare).
    float4 frame_random = hash4(frame, float4(1.0, 2.0, 3.0, 4.0));
    float2 weave = (frame_random.xy - 0.5) * 0.004;
    float4 c = tex2D(input, uv + weave);
    float3 rgb = c.rgb / max(c.a, 0.0001);

    float grey = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = grey * float3(1.07, 0.95, 0.78);
    rgb *= 1.0 + (frame_random.z - 0.5) * 2.0 * Flicker;

    // Scratches: up to three thin bright or dark vertical lines per frame,
    // each at a random x and present only if its coin toss allows.
    for (int i = 0; i < 3; i++)
    {
        // The scratch's place, coin toss, width and brightness.
        float4 r = hash4(frame, float4(10.0, 20.0, 30.0, 40.0) + i);
        float present = step(r.y, ScratchAmount);
        float width = 0.0015 + 0.002 * r.z;
        float line_mask = 1.0 - smoothstep(0.0, width, abs(uv.x - r.x));
        rgb = lerp(rgb, float3(0.9, 0.85, 0.75) * (0.4 + r.w), line_mask * present);
    }

    // Dust and grain: a few dark specks on a coarse grid plus fine noise.
    float speck = step(1.0 - 0.02 * Dust, hash(floor(uv * 160.0), frame));
    rgb *= 1.0 - speck * 0.8;
    rgb += (hash(floor(uv * 977.0), frame + 5000.0) - 0.5) * 0.15 * Dust;

    float2 d = uv - 0.5;
    rgb *= 1.0 - Vignette * smoothstep(0.2, 0.75, length(d));
    rgb = saturate(rgb);
    return float4(rgb * c.a, c.a);
}
