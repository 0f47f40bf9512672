/// <class>CloudRevealTransitionEffect</class>
/// <description>The second picture appears through the gaps of drifting clouds, read from a cloud texture.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Width of the clouds' soft edges.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.15</defaultValue>
float Softness : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);
/// <summary>Greyscale clouds (fBm noise); its brightness decides where the new picture shows first.</summary>
sampler2D CloudMap : register(s2);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // The cloud texture drifts a little as the transition runs.
    float cloud = tex2D(CloudMap, uv * 0.8 + Progress * 0.1).r;
    float edge = Progress * (1 + Softness);
    float reveal = 1 - smoothstep(edge - Softness, edge, cloud);
    return lerp(tex2D(input, uv), tex2D(Texture2, uv), reveal);
}
