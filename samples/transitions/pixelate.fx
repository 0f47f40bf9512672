/// <class>PixelateTransitionEffect</class>
/// <description>The input breaks into ever bigger blocks, switches to the second picture at its coarsest and sharpens again.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Blocks across the picture at the coarsest moment.</summary>
/// <minValue>2</minValue>
/// <maxValue>64</maxValue>
/// <defaultValue>12</defaultValue>
float MinBlocks : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // 0 at both ends, 1 in the middle. The block count is MinBlocks in the middle and grows
    // without bound towards the ends, so that at Progress 0 and 1 the blocks are far smaller
    // than a pixel and the pictures are shown exactly.
    float coarse = 1 - abs(Progress * 2 - 1);
    float blocks = MinBlocks / max(coarse * coarse, 0.0001);
    float2 q = (floor(uv * blocks) + 0.5) / blocks;
    float t = smoothstep(0.4, 0.6, Progress);
    return lerp(tex2D(input, q), tex2D(Texture2, q), t);
}
