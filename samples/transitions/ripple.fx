/// <class>RippleTransitionEffect</class>
/// <description>Circular ripples spread from the centre and carry the second picture in.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Number of ripple rings.</summary>
/// <minValue>1</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>25</defaultValue>
float Frequency : register(c1);

/// <summary>How far the ripples push pixels.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.03</defaultValue>
float Amplitude : register(c2);

/// <summary>Centre of the ripples.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c3);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 away = uv - Center;
    float d = length(away);
    float2 dir = away / max(d, 0.0001);
    // The waves travel outwards as Progress grows and calm down at both ends.
    float wave = sin(d * Frequency * 6.2831853 - Progress * 40);
    float2 offset = dir * wave * Amplitude * sin(Progress * 3.14159265);
    float2 q = uv + offset;
    return lerp(tex2D(input, q), tex2D(Texture2, q), Progress);
}
