/// <class>GloomEffect</class>
/// <description>The dark twin of bloom: shadows spread and deepen while colours wash out, for a moody, overcast look.</description>

/// <summary>Strength of the spreading darkness.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.7</defaultValue>
float GloomIntensity : register(c0);

/// <summary>Brightness below which an area counts as dark.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.6</defaultValue>
float Threshold : register(c1);

/// <summary>Saturation of the result (1 keeps the colours).</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.6</defaultValue>
float Saturation : register(c2);

/// <summary>How far the darkness spreads, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.012</defaultValue>
float Radius : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // Blur the neighbourhood a little so the darkness bleeds over edges.
    float4 n = c;
    n += tex2D(input, uv + float2( Radius, 0));
    n += tex2D(input, uv + float2(-Radius, 0));
    n += tex2D(input, uv + float2(0,  Radius));
    n += tex2D(input, uv + float2(0, -Radius));
    n += tex2D(input, uv + float2( Radius,  Radius) * 0.7);
    n += tex2D(input, uv + float2(-Radius,  Radius) * 0.7);
    n += tex2D(input, uv + float2( Radius, -Radius) * 0.7);
    n += tex2D(input, uv + float2(-Radius, -Radius) * 0.7);
    n /= 9.0;
    float dark_luma = dot(n.rgb / max(n.a, 0.0001), float3(0.299, 0.587, 0.114));
    // 1 where the neighbourhood is black, 0 at and above the threshold.
    float gloom = saturate((Threshold - dark_luma) / Threshold);

    float3 rgb = c.rgb / max(c.a, 0.0001);
    rgb *= 1.0 - gloom * GloomIntensity;
    float luma = dot(rgb, float3(0.299, 0.587, 0.114));
    rgb = saturate(lerp(luma.xxx, rgb, Saturation));
    return float4(rgb * c.a, c.a);
}
