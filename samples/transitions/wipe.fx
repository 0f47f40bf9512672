/// <class>WipeTransitionEffect</class>
/// <description>Wipes the second picture across the input along a chosen direction, with a soft edge.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Direction the wipe travels in (need not be unit length).</summary>
/// <minValue>-1,-1</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>1,0.3</defaultValue>
float2 Direction : register(c1);

/// <summary>Width of the soft edge, as a fraction of the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.08</defaultValue>
float Feather : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 dir = normalize(Direction + float2(0.00001, 0));
    // Project the pixel and the picture's corners on the direction: the wipe runs from the
    // first corner it meets to the last one, whatever the angle.
    float along = dot(uv, dir);
    float start = min(0, dir.x) + min(0, dir.y);
    float span = abs(dir.x) + abs(dir.y);
    float t = (along - start) / span;
    float edge = Progress * (1 + Feather);
    // smoothstep needs distinct edges (equal ones divide by zero): keep a sliver of softness.
    float reveal = 1 - smoothstep(edge - max(Feather, 0.0001), edge, t);
    return lerp(tex2D(input, uv), tex2D(Texture2, uv), reveal);
}
