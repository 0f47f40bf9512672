/// <class>LineRevealTransitionEffect</class>
/// <description>A glowing line sweeps across and leaves the second picture behind it.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Direction the line moves in.</summary>
/// <minValue>-1,-1</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.3,1</defaultValue>
float2 Direction : register(c1);

/// <summary>Colour of the glowing line.</summary>
/// <defaultValue>#FFFFE08A</defaultValue>
float4 LineColor : register(c2);

/// <summary>Width of the line, as a fraction of the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.2</maxValue>
/// <defaultValue>0.03</defaultValue>
float LineWidth : register(c3);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 dir = normalize(Direction + float2(0, 0.00001));
    float start = min(0, dir.x) + min(0, dir.y);
    float t = (dot(uv, dir) - start) / (abs(dir.x) + abs(dir.y));
    float edge = lerp(-LineWidth, 1 + LineWidth, Progress);
    float behind = step(t, edge);
    float4 c = lerp(tex2D(input, uv), tex2D(Texture2, uv), behind);
    // The line itself: a bright band centred on the edge, premultiplied before adding.
    float glow = saturate(1 - abs(t - edge) / max(LineWidth, 0.0001));
    // (`line` is a reserved word in HLSL, hence `stripe`.)
    float4 stripe = float4(LineColor.rgb * LineColor.a, LineColor.a) * glow * glow;
    return stripe + (1 - stripe.a) * c;
}
