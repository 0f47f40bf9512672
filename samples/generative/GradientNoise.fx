/// <class>GradientNoiseEffect</class>
/// <description>Perlin-style gradient noise: random slopes on a grid, blended smoothly and summed over octaves, shown as marble-like veins or plain noise.</description>
/// <profile>ps_3_0</profile>

/// <summary>Size of the largest features: grid cells across the element's height.</summary>
/// <minValue>1</minValue>
/// <maxValue>64</maxValue>
/// <defaultValue>3</defaultValue>
float Scale : register(c0);

/// <summary>Number of octaves summed (1 to 6).</summary>
/// <minValue>1</minValue>
/// <maxValue>6</maxValue>
/// <defaultValue>5</defaultValue>
float Octaves : register(c1);

/// <summary>Marble veins: 0 shows the plain noise, higher values bend sine stripes by it.</summary>
/// <minValue>0</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>6</defaultValue>
float Marble : register(c2);

/// <summary>Animation time; moves through the noise.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>0</defaultValue>
float Time : register(c3);

/// <summary>Colour of the low values.</summary>
/// <defaultValue>#FF2B2D42</defaultValue>
float4 LowColor : register(c4);

/// <summary>Colour of the high values.</summary>
/// <defaultValue>#FFEDF2F4</defaultValue>
float4 HighColor : register(c5);

/// <summary>Width / height of the element, so the features are not stretched.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c6);

sampler2D input : register(s0);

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

// Gradient noise: each corner contributes the height of its random slope
// at this point; the quintic fade 6t^5 - 15t^4 + 10t^3 blends them with
// continuous first and second derivatives. The result is about [-0.7, 0.7].
float gradient_noise(float2 p)
{
    float2 i = floor(p);
    float2 f = frac(p);
    float2 w = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    // A pseudo-random unit vector (cos, sin) per corner: i, i + (1, 0), i + (0, 1), i + (1, 1)
    // as the lanes x, y, z, w.
    float4 angle = hash4(i.x + float4(0, 1, 0, 1), i.y + float4(0, 0, 1, 1)) * 6.2831853;
    float4 s;
    float4 co;
    sincos(angle, s, co);
    float a = dot(float2(co.x, s.x), f);
    float b = dot(float2(co.y, s.y), f - float2(1, 0));
    float c = dot(float2(co.z, s.z), f - float2(0, 1));
    float d = dot(float2(co.w, s.w), f - float2(1, 1));
    return lerp(lerp(a, b, w.x), lerp(c, d, w.x), w.y);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv * float2(AspectRatio, 1.0) * Scale + float2(Time * 0.3, Time * 0.1);
    float sum = 0;
    float amplitude = 0.5;
    for (int o = 0; o < 6; o++)
    {
        sum += gradient_noise(p) * amplitude * saturate(Octaves - o);
        amplitude *= 0.5;
        p = float2(p.x * 1.6 - p.y * 1.2, p.x * 1.2 + p.y * 1.6) + 3.7;
    }
    // Plain noise mapped to [0, 1], or marble: sine stripes along x whose
    // phase is pushed around by the noise (turbulence).
    float plain = saturate(sum + 0.5);
    float veins = 0.5 + 0.5 * sin(uv.x * Scale * 4.0 + sum * Marble);
    float v = Marble > 0.0 ? veins : plain;
    float4 col = lerp(LowColor, HighColor, v);
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
