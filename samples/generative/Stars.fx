/// <class>StarsEffect</class>
/// <description>A twinkling star field over a deep night-sky gradient; each star has its own place, size, colour and twinkle; animate Time.</description>
/// <profile>ps_3_0</profile>

/// <summary>Number of star cells across the element's height (about one star per cell).</summary>
/// <minValue>4</minValue>
/// <maxValue>100</maxValue>
/// <defaultValue>18</defaultValue>
float Density : register(c0);

/// <summary>Overall brightness of the stars.</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1.2</defaultValue>
float Brightness : register(c1);

/// <summary>Animation time in seconds, for the twinkling.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>0</defaultValue>
float Time : register(c2);

/// <summary>Colour of the sky at the top.</summary>
/// <defaultValue>#FF02030C</defaultValue>
float4 SkyTop : register(c3);

/// <summary>Colour of the sky at the bottom.</summary>
/// <defaultValue>#FF101C3C</defaultValue>
float4 SkyBottom : register(c4);

/// <summary>Width / height of the element, so the stars are round.</summary>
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
float3 mod1021(float3 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float3 scramble(float3 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Three independent values in [0, 1) per whole-numbered cell: lanes start from salted x.
float3 hash3(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float3(0.0, 101.0, 202.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv * float2(AspectRatio, 1.0) * Density;
    float2 base = floor(p);
    float3 rgb = lerp(SkyTop.rgb, SkyBottom.rgb, uv.y);
    // Each cell holds one star somewhere inside it; a star's glow reaches
    // into the neighbouring cells, so look at the 3x3 block around us.
    for (int y = -1; y <= 1; y++)
    {
        for (int x = -1; x <= 1; x++)
        {
            float2 cell = base + float2(x, y);
            float3 h = hash3(cell);
            float2 star = cell + 0.15 + 0.7 * h.xy;
            float d2 = dot(p - star, p - star);
            // Mostly small faint stars, a few big bright ones (h.z cubed).
            float size = 0.002 + 0.02 * h.z * h.z * h.z;
            float twinkle = 0.75 + 0.25 * sin(Time * (2.0 + 3.0 * h.x) + h.y * 6.2831853);
            float glow = size / (d2 + size * 0.05) * 0.05 * twinkle;
            // Colour temperature from bluish to warm.
            float3 tint = lerp(float3(0.75, 0.85, 1.0), float3(1.0, 0.9, 0.7), h.y);
            rgb += tint * glow * Brightness;
        }
    }
    rgb = saturate(rgb);
    float a = tex2D(input, uv).a;
    return float4(rgb * a, a);
}
