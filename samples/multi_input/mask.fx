/// <class>TextureMaskEffect</class>
/// <description>Cuts the input out with a mask picture: where the mask is white the input shows, where it is black it becomes transparent.</description>

// The mask's straight brightness times its alpha is the coverage; a smoothstep around
// Threshold turns soft masks into crisp ones (Feather sets how soft the edge stays).
// Multiplying the whole premultiplied colour by the coverage is exactly "input in mask".

/// <summary>Mask brightness where the edge of the cut-out lies.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Threshold : register(c0);

/// <summary>Softness of the cut-out's edge.</summary>
/// <minValue>0.001</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.2</defaultValue>
float Feather : register(c1);

/// <summary>1 keeps the input where the mask is dark instead.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float Invert : register(c2);

sampler2D input : register(s0);
/// <summary>The mask: its brightness (and alpha) say where the input is kept.</summary>
sampler2D Mask : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 m = tex2D(Mask, uv);
    // Premultiplied brightness: already zero where the mask is transparent.
    float level = dot(m.rgb, float3(0.2126, 0.7152, 0.0722));
    level = lerp(level, m.a - level, step(0.5, Invert));
    float keep = smoothstep(Threshold - Feather * 0.5, Threshold + Feather * 0.5, level);
    return tex2D(input, uv) * keep;
}
