/// <class>RadialWipeTransitionEffect</class>
/// <description>A clock hand sweeps round the centre and reveals the second picture behind it.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Centre the hand turns around.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c1);

/// <summary>Softness of the hand's edge, in turns.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.2</maxValue>
/// <defaultValue>0.02</defaultValue>
float Feather : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = uv - Center;
    // Angle clockwise from twelve o'clock, in turns 0..1 (y grows downwards on screen).
    float turn = frac(atan2(p.x, -p.y) / 6.2831853 + 1);
    float edge = Progress * (1 + Feather);
    // smoothstep needs distinct edges (equal ones divide by zero): keep a sliver of softness.
    float reveal = 1 - smoothstep(edge - max(Feather, 0.0001), edge, turn);
    return lerp(tex2D(input, uv), tex2D(Texture2, uv), reveal);
}
