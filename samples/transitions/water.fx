/// <class>WaterTransitionEffect</class>
/// <description>The second picture rises like water from the bottom, behind a wavy, refracting surface.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Height of the waves on the water line.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.03</defaultValue>
float WaveHeight : register(c1);

/// <summary>Number of waves across the picture.</summary>
/// <minValue>1</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>5</defaultValue>
float Waves : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // The water line: from just below the picture up to just above it, with two mixed waves.
    float level = 1 + WaveHeight - Progress * (1 + 2 * WaveHeight);
    float wave = sin(uv.x * Waves * 6.2831853 + Progress * 12) * 0.6
               + sin(uv.x * Waves * 15.0 - Progress * 20) * 0.4;
    float surface = level + wave * WaveHeight;
    float under = step(surface, uv.y);
    // The water's own disturbance (refraction, wobble, foam) fades out at both ends, so the
    // transition starts and ends on the undistorted pictures.
    float active = saturate(min(Progress, 1 - Progress) * 20);
    // Under water the new picture is bent a little; just above the line the old one wobbles.
    float depth = uv.y - surface;
    // (Reusing the surface's wave for the bend keeps this within ps_2_0's instruction budget.)
    float2 bent = uv + float2(wave * 0.004, 0) * under * active;
    float4 newColor = tex2D(Texture2, bent);
    float4 oldColor = tex2D(input, uv + float2(0, wave * 0.01 * saturate(1 + depth * 20) * active));
    // A thin bright foam line at the surface.
    float foam = (1 - saturate(abs(depth) * 150)) * 0.35 * active;
    float4 c = lerp(oldColor, newColor, under);
    // Foam is light on the surface: it brightens, within alpha, and leaves opacity alone.
    return float4(min(c.rgb + foam * c.a, c.a), c.a);
}
