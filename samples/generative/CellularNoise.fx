// Profile: ps_3_0
/// <class>CellularNoiseEffect</class>
/// <description>Worley (cellular) noise: random points scattered on a grid, each pixel shaded by its distance to the nearest one, like cells, scales or cracked mud.</description>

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

float2 hash2(float2 cell)
{
    float3 p = frac(cell.xyx * float3(0.1031, 0.1030, 0.0973));
    p += dot(p, p.yzx + 33.33);
    return frac((p.xx + p.yz) * p.zy);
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
