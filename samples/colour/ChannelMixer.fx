/// <class>ChannelMixerEffect</class>
/// <description>Builds each output channel as a weighted mix of the input's red, green and blue, like a darkroom channel mixer.</description>

/// <summary>Weights of input (red, green, blue) in the output red.</summary>
/// <minValue>-2,-2,-2</minValue>
/// <maxValue>2,2,2</maxValue>
/// <defaultValue>0.9,0.3,-0.1</defaultValue>
float3 RedMix : register(c0);

/// <summary>Weights of input (red, green, blue) in the output green.</summary>
/// <minValue>-2,-2,-2</minValue>
/// <maxValue>2,2,2</maxValue>
/// <defaultValue>0.1,0.8,0.1</defaultValue>
float3 GreenMix : register(c1);

/// <summary>Weights of input (red, green, blue) in the output blue.</summary>
/// <minValue>-2,-2,-2</minValue>
/// <maxValue>2,2,2</maxValue>
/// <defaultValue>-0.1,0.3,0.9</defaultValue>
float3 BlueMix : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = c.rgb / max(c.a, 0.0001);
    // A 3x3 matrix product, one row per output channel; clamping needs the
    // straight colour, hence the unpremultiply.
    float3 mixed = float3(dot(rgb, RedMix), dot(rgb, GreenMix), dot(rgb, BlueMix));
    rgb = saturate(mixed);
    return float4(rgb * c.a, c.a);
}
