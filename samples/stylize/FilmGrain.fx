/// <class>FilmGrainEffect</class>
/// <description>Adds fine, animated photographic grain, strongest in the midtones as on real film; animate Time for a moving grain.</description>

/// <summary>Strength of the grain.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.12</defaultValue>
float Intensity : register(c0);

/// <summary>Grain size: number of grains across the element's height.</summary>
/// <minValue>50</minValue>
/// <maxValue>2000</maxValue>
/// <defaultValue>300</defaultValue>
float GrainDensity : register(c1);

/// <summary>Animation time in seconds; the grain pattern changes 24 times a second.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>1</defaultValue>
float Time : register(c2);

sampler2D input : register(s0);

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
float mod1021(float x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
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
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // A white-noise value in [-0.5, 0.5) per grain and frame, 24 frames a second.
    float noise = hash(floor(uv * GrainDensity), floor(Time * 24.0)) - 0.5;
    // Film grain shows most in the midtones: weight by l (1 - l).
    float l = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = saturate(rgb + noise * Intensity * 4.0 * l * (1.0 - l));
    return float4(rgb * c.a, c.a);
}
