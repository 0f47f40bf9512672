/// <class>ChannelMergeEffect</class>
/// <description>Builds one colour picture from three: the brightness of each input becomes the red, green or blue channel.</description>

// Like an astronomer's colour composite made of three filtered exposures. Each channel takes
// the straight (un-premultiplied) brightness of its source; the result's alpha is the
// largest of the three alphas, and the colour is re-premultiplied by it.

/// <summary>Gain of the red channel.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float RedGain : register(c0);

/// <summary>Gain of the green channel.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float GreenGain : register(c1);

/// <summary>Gain of the blue channel.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>1</defaultValue>
float BlueGain : register(c2);

/// <summary>Source of the red channel.</summary>
sampler2D input : register(s0);
/// <summary>Source of the green channel.</summary>
sampler2D GreenSource : register(s1);
/// <summary>Source of the blue channel.</summary>
sampler2D BlueSource : register(s2);

float Brightness(float4 c)
{
    return dot(c.rgb / max(c.a, 0.0001), float3(0.2126, 0.7152, 0.0722));
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 r = tex2D(input, uv);
    float4 g = tex2D(GreenSource, uv);
    float4 b = tex2D(BlueSource, uv);
    float3 rgb = saturate(float3(Brightness(r) * RedGain, Brightness(g) * GreenGain, Brightness(b) * BlueGain));
    float a = max(r.a, max(g.a, b.a));
    return float4(rgb * a, a);
}
