/// <class>SmoothSwirlGridTransitionEffect</class>
/// <description>Every cell of a grid swirls smoothly around its own centre while the pictures cross-fade.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Cells across the picture.</summary>
/// <minValue>1</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>4</defaultValue>
float Cells : register(c1);

/// <summary>Twist at the centre of each cell at mid-transition, in radians.</summary>
/// <minValue>0</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>8</defaultValue>
float Twist : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 cell = floor(uv * Cells);
    float2 local = frac(uv * Cells) - 0.5;
    float r = length(local);
    // The twist falls off smoothly to zero at the cell's inscribed circle, so the grid's seams
    // never tear.
    float falloff = 1 - smoothstep(0, 0.5, r);
    float angle = Twist * falloff * falloff * sin(Progress * 3.14159265);
    float s, c;
    sincos(angle, s, c);
    float2 q = (cell + float2(local.x * c - local.y * s, local.x * s + local.y * c) + 0.5) / Cells;
    return lerp(tex2D(input, q), tex2D(Texture2, q), Progress);
}
