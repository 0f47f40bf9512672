/// <class>ValueNoiseEffect</class>
/// <description>Soft cloudy noise: random values on a grid, smoothly interpolated and summed over several octaves (fractal value noise).</description>
/// <profile>ps_3_0</profile>

/// <summary>Size of the largest features: grid cells across the element's height.</summary>
/// <minValue>1</minValue>
/// <maxValue>64</maxValue>
/// <defaultValue>4</defaultValue>
float Scale : register(c0);

/// <summary>Number of octaves summed (1 to 6); more adds finer detail.</summary>
/// <minValue>1</minValue>
/// <maxValue>6</maxValue>
/// <defaultValue>5</defaultValue>
float Octaves : register(c1);

/// <summary>Offset of the pattern; animate it to drift the clouds.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>100,100</maxValue>
/// <defaultValue>0,0</defaultValue>
float2 Offset : register(c2);

/// <summary>Colour of the low values.</summary>
/// <defaultValue>#FF1B263B</defaultValue>
float4 LowColor : register(c3);

/// <summary>Colour of the high values.</summary>
/// <defaultValue>#FFE0E1DD</defaultValue>
float4 HighColor : register(c4);

/// <summary>Width / height of the element, so the features are not stretched.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c5);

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

// One octave: bilinear interpolation of the four corner values with a
// smoothstep-shaped weight, so the result has no visible grid creases.
float value_noise(float2 p)
{
    float2 i = floor(p);
    float2 f = frac(p);
    float2 w = f * f * (3.0 - 2.0 * f);
    // The corners i, i + (1, 0), i + (0, 1), i + (1, 1) as the lanes x, y, z, w.
    float4 h = hash4(i.x + float4(0, 1, 0, 1), i.y + float4(0, 0, 1, 1));
    return lerp(lerp(h.x, h.y, w.x), lerp(h.z, h.w, w.x), w.y);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv * float2(AspectRatio, 1.0) * Scale + Offset;
    // Fractal sum: each octave doubles the frequency and halves the weight.
    // A fixed loop of 6 with a weight of 0 past Octaves keeps the loop static.
    float sum = 0;
    float norm = 0;
    float amplitude = 0.5;
    for (int o = 0; o < 6; o++)
    {
        float on = saturate(Octaves - o);
        sum += value_noise(p) * amplitude * on;
        norm += amplitude * on;
        amplitude *= 0.5;
        // Rotate a little between octaves so grid axes do not line up.
        p = float2(p.x * 1.6 - p.y * 1.2, p.x * 1.2 + p.y * 1.6) + 5.3;
    }
    float v = sum / max(norm, 0.0001);
    float4 col = lerp(LowColor, HighColor, v);
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
