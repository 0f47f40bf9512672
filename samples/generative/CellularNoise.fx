/// <class>CellularNoiseEffect</class>
/// <description>Worley (cellular) noise: random points scattered on a grid, each pixel shaded by its distance to the nearest one, like cells, scales or cracked mud.</description>
/// <profile>ps_3_0</profile>

/// <summary>Number of cells across the element's height.</summary>
/// <minValue>1</minValue>
/// <maxValue>64</maxValue>
/// <defaultValue>6</defaultValue>
float Scale : register(c0);

/// <summary>Width of the dark borders between cells (0 shows smooth distance shading only).</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.08</defaultValue>
float BorderWidth : register(c1);

/// <summary>Animation time; the points wander around their cells.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>0</defaultValue>
float Time : register(c2);

/// <summary>Colour at the cell centres.</summary>
/// <defaultValue>#FFF4D35E</defaultValue>
float4 CellColor : register(c3);

/// <summary>Colour of the borders.</summary>
/// <defaultValue>#FF3D2B1F</defaultValue>
float4 BorderColor : register(c4);

/// <summary>Width / height of the element, so the cells are not stretched.</summary>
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
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Two independent values in [0, 1) per whole-numbered cell: the second lane starts from a salted x.
float2 hash2(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float2(0.0, 101.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv * float2(AspectRatio, 1.0) * Scale;
    float2 base = floor(p);
    // The nearest and second-nearest feature points: one per cell, so the
    // 3x3 block of cells around this one is enough to find both.
    float nearest = 8.0;
    float second = 8.0;
    for (int y = -1; y <= 1; y++)
    {
        for (int x = -1; x <= 1; x++)
        {
            float2 cell = base + float2(x, y);
            float2 h = hash2(cell);
            float2 point_pos = cell + 0.5 + 0.4 * sin(Time + 6.2831853 * h);
            float d = length(p - point_pos);
            second = min(second, max(nearest, d));
            nearest = min(nearest, d);
        }
    }
    // Shade by the distance to the nearest point; the difference to the
    // second nearest is small only along cell borders.
    float3 rgb = CellColor.rgb * (1.0 - 0.6 * saturate(nearest));
    float border = 1.0 - smoothstep(BorderWidth * 0.5, BorderWidth + 0.0001, second - nearest);
    rgb = lerp(rgb, BorderColor.rgb, border);
    float a = tex2D(input, uv).a;
    return float4(rgb * a, a);
}
