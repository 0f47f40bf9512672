/// <class>WaveTransitionEffect</class>
/// <description>Both pictures wave like a flag while the second one fades in.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Number of waves down the picture.</summary>
/// <minValue>1</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>6</defaultValue>
float Frequency : register(c1);

/// <summary>Sideways swing of the waves at mid-transition.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.2</maxValue>
/// <defaultValue>0.02</defaultValue>
float Amplitude : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float swing = sin(Progress * 3.14159265) * Amplitude;
    float2 q = uv;
    q.x += sin(uv.y * Frequency * 6.2831853 + Progress * 9.4247780) * swing;
    q.y += cos(uv.x * Frequency * 3.14159265 + Progress * 6.2831853) * swing * 0.5;
    return lerp(tex2D(input, q), tex2D(Texture2, q), Progress);
}
