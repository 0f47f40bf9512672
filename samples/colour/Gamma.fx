/// <class>GammaEffect</class>
/// <description>Applies a gamma curve, brightening or darkening the midtones while black and white stay put.</description>

/// <summary>Gamma: above 1 brightens the midtones, below 1 darkens them.</summary>
/// <minValue>0.2</minValue>
/// <maxValue>5</maxValue>
/// <defaultValue>1.4</defaultValue>
float Gamma : register(c0);

/// <summary>Per-channel weighting of the gamma (white applies it equally to all channels).</summary>
/// <defaultValue>#FFFFFFFF</defaultValue>
float4 ChannelWeights : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 rgb = saturate(c.rgb / max(c.a, 0.0001));
    // Each channel's exponent goes from 1 (weight 0) to 1/Gamma (weight 1).
    float3 exponent = lerp(float3(1.0, 1.0, 1.0), (1.0 / Gamma).xxx, ChannelWeights.rgb);
    rgb = pow(rgb, exponent);
    return float4(rgb * c.a, c.a);
}
