/// <class>ChromaKeyCompositeEffect</class>
/// <description>Green-screen compositing: pixels of the input close to the key colour become transparent and let the background picture through.</description>

// Distance to the key is measured in chroma only (colour minus its brightness), so shadows on
// the green screen are keyed out too. Between Tolerance and Tolerance + Softness the input
// fades out; spill suppression pulls the key colour out of the edges that remain.

/// <summary>The colour to key out.</summary>
/// <defaultValue>#FF1FBF3A</defaultValue>
float4 KeyColor : register(c0);

/// <summary>Chroma distance under which pixels are fully keyed out.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.2</defaultValue>
float Tolerance : register(c1);

/// <summary>Width of the fade between keyed and kept pixels.</summary>
/// <minValue>0.001</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.15</defaultValue>
float Softness : register(c2);

sampler2D input : register(s0);
/// <summary>The picture that shows where the key colour was.</summary>
sampler2D Background : register(s1);

float3 Chroma(float3 c)
{
    return c - dot(c, float3(0.299, 0.587, 0.114));
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 straight = c.rgb / max(c.a, 0.0001);
    float d = length(Chroma(straight) - Chroma(KeyColor.rgb));
    float keep = smoothstep(Tolerance, Tolerance + Softness, d);
    // Spill: lower the channel the key is strongest in towards the average of the others.
    float3 k = KeyColor.rgb;
    float3 dominant = step(max(max(k.r, k.g), k.b) - 0.0001, k);
    float3 rest = 1 - dominant;
    float others = dot(straight, rest) / max(dot(rest, float3(1, 1, 1)), 1);
    straight = lerp(straight, min(straight, others), dominant * (1 - keep));
    float4 fg = float4(straight * c.a, c.a) * keep;
    return fg + (1 - fg.a) * tex2D(Background, uv);
}
