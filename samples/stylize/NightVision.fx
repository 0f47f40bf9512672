/// <class>NightVisionEffect</class>
/// <description>The view through night-vision goggles: amplified green brightness, noise, and a round eyepiece mask.</description>

/// <summary>Light amplification.</summary>
/// <minValue>1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>2.2</defaultValue>
float Gain : register(c0);

/// <summary>Strength of the sensor noise.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.12</defaultValue>
float Noise : register(c1);

/// <summary>Animation time; changes the noise.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>0.5</defaultValue>
float Time : register(c2);

/// <summary>Width / height of the element, so the eyepiece is round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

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
    float l = dot(c.rgb / max(c.a, 0.0001), float3(0.299, 0.587, 0.114));
    // Sensor noise: a value per speck and frame, 24 frames a second.
    float n = hash(floor(uv * 400.0), floor(Time * 24.0));
    // Image intensifiers amplify, then saturate; the phosphor is green.
    float v = saturate(l * Gain + (n - 0.5) * Noise);
    float3 rgb = v * float3(0.35, 1.0, 0.4);
    // Round eyepiece with a soft dark rim.
    float r = length((uv - 0.5) * float2(AspectRatio, 1.0));
    rgb *= 1.0 - smoothstep(0.42, 0.5, r);
    return float4(rgb * c.a, c.a);
}
