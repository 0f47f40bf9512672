/// <class>ZoomTransitionEffect</class>
/// <description>The input zooms towards the viewer and fades out while the second picture zooms in from afar.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>How much the pictures are scaled at the ends of the zoom.</summary>
/// <minValue>1</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>3</defaultValue>
float Strength : register(c1);

/// <summary>Point the zoom heads for.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // The old picture grows from 1x to Strength x, the new one from 1/Strength x to 1x.
    float oldScale = lerp(1, Strength, Progress);
    float newScale = lerp(1 / Strength, 1, Progress);
    float2 oldUv = Center + (uv - Center) / oldScale;
    float2 newUv = Center + (uv - Center) / newScale;
    // The new picture, still smaller than the element, fades in over the old one inside its
    // own frame only; at Progress 1 its frame is the whole element.
    float2 inside = step(0, newUv) * step(newUv, 1);
    float t = smoothstep(0.2, 0.8, Progress) * inside.x * inside.y;
    return lerp(tex2D(input, oldUv), tex2D(Texture2, newUv), t);
}
