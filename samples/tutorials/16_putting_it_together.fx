/// <class>Lesson16OldFilmEffect</class>
/// <description>Lesson 16: putting it together. An old film look from everything so far: sepia through colour maths, a vignette from coordinates, jitter from distortion, grain and scratches from noise.</description>
/// <profile>ps_3_0</profile>

// ---------------------------------------------------------------------------------------------
// Lesson 16 - Putting it together
// ---------------------------------------------------------------------------------------------
// Real effects combine the small ideas of the earlier lessons. This one is too long for
// ps_2_0's 64 arithmetic instructions (count the hashes!), so it targets ps_3_0 (lesson 15).
//   1. jitter the frame a little, as a worn projector would      (lesson 9: distortion)
//   2. turn the picture sepia                                     (lessons 5 and 6)
//   3. darken the corners                                         (lesson 7: coordinates)
//   4. add grain and a few vertical scratches                     (lesson 14: noise)
//   5. flicker the brightness over time
// Time is the only thing to animate: every random choice is a hash of it.
// ---------------------------------------------------------------------------------------------

/// <summary>Animate from 0 upwards: every value gives a new frame of jitter, grain and scratches.</summary>
/// <minValue>0</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>7</defaultValue>
float Time : register(c0);

/// <summary>Strength of the sepia toning.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.85</defaultValue>
float Sepia : register(c1);

/// <summary>Strength of grain, scratches and flicker.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Wear : register(c2);

sampler2D input : register(s0);

// The hash of lesson 14: whole numbers in, exact float arithmetic, a value in [0, 1) out.
float mod1021(float x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
float Hash(float2 p)
{
    return scramble(mod1021(scramble(mod1021(p.x)) + p.y)) / 1021.0;
}
// Three whole numbers: one more "add, scramble" step.
float Hash(float3 p)
{
    return scramble(mod1021(scramble(mod1021(scramble(mod1021(p.x)) + p.y)) + p.z)) / 1021.0;
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float frame = floor(Time * 12);

    // 1. Jitter: the whole frame moves by a tiny random amount.
    float2 jitter = (float2(Hash(float2(frame, 1)), Hash(float2(frame, 2))) - 0.5) * 0.004 * Wear;
    float4 c = tex2D(input, uv + jitter);
    float3 straight = c.rgb / max(c.a, 0.0001);

    // 2. Sepia: a brownish tint of the luma.
    float luma = dot(straight, float3(0.2126, 0.7152, 0.0722));
    float3 toned = luma * float3(1.07, 0.85, 0.62);
    straight = lerp(straight, toned, Sepia);

    // 3. Vignette.
    float2 p = uv - 0.5;
    straight *= 1 - smoothstep(0.25, 0.75, length(p)) * 0.7;

    // 4. Grain (white noise per pixel and frame) and scratches (thin bright vertical lines at
    //    random places, a few per frame).
    float grain = (Hash(float3(floor(uv * 731), frame)) - 0.5) * 0.25 * Wear;
    float scratch = 0;
    for (int i = 0; i < 3; i++)
    {
        float x = Hash(float2(frame, i + 10));
        float visible = step(0.55, Hash(float2(frame, i + 20)));
        scratch += visible * (1 - smoothstep(0.0, 0.0015, abs(uv.x - x)));
    }
    straight += grain + scratch * 0.5 * Wear;

    // 5. Flicker: the frame's brightness wobbles a little.
    straight *= 1 + (Hash(float2(frame, 3)) - 0.5) * 0.15 * Wear;

    return float4(saturate(straight) * c.a, c.a);
}
