/// <class>SwirlTransitionEffect</class>
/// <description>Twists the input into a whirlpool that untwists into the second picture.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Turns of twist at the middle of the transition.</summary>
/// <minValue>0</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.5</defaultValue>
float Twist : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv - 0.5;
    float r = length(p);
    // Strongest at the centre, fading to nothing at the rim; strongest mid-transition.
    float strength = sin(Progress * 3.14159265) * Twist * 6.2831853;
    float angle = strength * saturate(1 - r * 1.4142136);
    float s, c;
    sincos(angle, s, c);
    float2 q = float2(p.x * c - p.y * s, p.x * s + p.y * c) + 0.5;
    return lerp(tex2D(input, q), tex2D(Texture2, q), Progress);
}
