/// <class>{class_name}</class>
/// <description>What {class_name} does, in one sentence.</description>
// For shader model 3 (loops, tex2Dlod, 224 registers), add the line /// <profile>ps_3_0</profile> above.

// The element the effect is applied to.
sampler2D input : register(s0);

/// <summary>Describe this parameter: it becomes a dependency property.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>1</defaultValue>
float Strength : register(c0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 color = tex2D(input, uv);
    // Start here: this blends between the picture and its negative.
    float3 negative = color.a - color.rgb;
    color.rgb = lerp(color.rgb, negative, Strength);
    return color;
}
