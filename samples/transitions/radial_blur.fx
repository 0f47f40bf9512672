/// <class>RadialBlurTransitionEffect</class>
/// <description>Both pictures streak outwards from a centre, as if zooming at speed, while one replaces the other.</description>
/// <profile>ps_3_0</profile>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Length of the streaks at the middle of the transition.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Strength : register(c1);

/// <summary>Centre the streaks radiate from.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c2);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

// 16 taps along the line to the centre, for each picture: 32 texture reads, more than ps_2_0's
// limit allows with the arithmetic around them, so this one is ps_3_0.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float amount = sin(Progress * 3.14159265) * Strength;
    float2 toCenter = (Center - uv) * amount;
    float4 oldSum = 0;
    float4 newSum = 0;
    for (int i = 0; i < 16; i++)
    {
        float2 q = uv + toCenter * (i / 15.0);
        oldSum += tex2D(input, q);
        newSum += tex2D(Texture2, q);
    }
    return lerp(oldSum, newSum, Progress) / 16;
}
