/// <class>SlideTransitionEffect</class>
/// <description>The second picture slides in and pushes the input out.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Direction the pictures move in (1,0 pushes to the right).</summary>
/// <minValue>-1,-1</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>-1,0</defaultValue>
float2 Direction : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 shift = Direction * Progress;
    float2 oldUv = uv - shift;
    float2 newUv = oldUv + Direction;
    // Inside the old picture's rectangle we see the old picture, elsewhere the new one.
    float2 inside = step(0, oldUv) * step(oldUv, 1);
    float showOld = inside.x * inside.y;
    return lerp(tex2D(Texture2, newUv), tex2D(input, oldUv), showOld);
}
