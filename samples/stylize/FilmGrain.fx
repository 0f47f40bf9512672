// Profile: ps_2_0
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

/// <summary>Animation time; each new value gives a new grain pattern.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>1</defaultValue>
float Time : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    float2 grain_cell = floor(uv * GrainDensity) + frac(Time * 7.31) * 113.0;
    // Scrambled sine: a white-noise value in [-0.5, 0.5) per grain and frame.
    float noise = frac(sin(dot(grain_cell, float2(12.9898, 78.233))) * 43758.5453) - 0.5;
    // Film grain shows most in the midtones: weight by l (1 - l).
    float l = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = saturate(rgb + noise * Intensity * 4.0 * l * (1.0 - l));
    return float4(rgb * c.a, c.a);
}
