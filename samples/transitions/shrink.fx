/// <class>ShrinkTransitionEffect</class>
/// <description>The input shrinks away into a point, uncovering the second picture behind it.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Point the input shrinks towards.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float scale = max(1 - Progress, 0.0001);
    float2 q = Center + (uv - Center) / scale;
    float2 inside = step(0, q) * step(q, 1);
    // Inside the shrinking frame the old picture, outside it the new one. (Not source-over:
    // where the old picture is transparent it must stay so, or Progress 0 would not show it.)
    return lerp(tex2D(Texture2, uv), tex2D(input, q), inside.x * inside.y);
}
