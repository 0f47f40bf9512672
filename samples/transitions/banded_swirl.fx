/// <class>BandedSwirlTransitionEffect</class>
/// <description>Concentric bands twist in alternating directions while the pictures cross-fade.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Number of bands from the centre to the rim.</summary>
/// <minValue>1</minValue>
/// <maxValue>40</maxValue>
/// <defaultValue>6</defaultValue>
float Bands : register(c1);

/// <summary>Twist of each band at mid-transition, in radians.</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>0.35</defaultValue>
float Twist : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv - 0.5;
    float r = length(p);
    // sin(r * Bands) flips sign from band to band, so neighbours turn opposite ways.
    float angle = sin(r * Bands * 6.2831853) * Twist * sin(Progress * 3.14159265);
    float s, c;
    sincos(angle, s, c);
    float2 q = float2(p.x * c - p.y * s, p.x * s + p.y * c) + 0.5;
    return lerp(tex2D(input, q), tex2D(Texture2, q), Progress);
}
