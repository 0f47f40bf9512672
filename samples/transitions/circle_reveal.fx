/// <class>CircleRevealTransitionEffect</class>
/// <description>A growing circle reveals the second picture.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Centre of the circle.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c1);

/// <summary>Width of the circle's soft rim.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.05</defaultValue>
float Feather : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // The circle grows until it reaches the corner farthest from the centre.
    float2 far = max(Center, 1 - Center);
    float radius = Progress * (length(far) + Feather);
    float d = distance(uv, Center);
    // smoothstep needs distinct edges (equal ones divide by zero): keep a sliver of softness.
    float reveal = 1 - smoothstep(radius - max(Feather, 0.0001), radius, d);
    return lerp(tex2D(input, uv), tex2D(Texture2, uv), reveal);
}
