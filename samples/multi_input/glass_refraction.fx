/// <class>GlassRefractionEffect</class>
/// <description>Looks at the input through patterned glass: the glass texture's slopes bend the light passing through it.</description>

// The glass texture is a height field (brighter = thicker glass). Light through a sloped pane
// is bent in proportion to the slope, which we get from the differences of neighbouring
// texels. A little of the glass's own brightness adds the sheen of the pane.

/// <summary>How strongly the glass bends the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.02</defaultValue>
float Refraction : register(c0);

/// <summary>Repeats of the glass pattern across the picture.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>2</defaultValue>
float Tiling : register(c1);

/// <summary>Highlights on the glass.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.15</defaultValue>
float Sheen : register(c2);

sampler2D input : register(s0);
/// <summary>Greyscale height map of the glass (glass blocks, ripples, streaks...).</summary>
sampler2D GlassTexture : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 p = frac(uv * Tiling);
    float texel = 1.0 / 128;
    float h = tex2D(GlassTexture, p).r;
    float hx = tex2D(GlassTexture, frac(p + float2(texel, 0))).r;
    float hy = tex2D(GlassTexture, frac(p + float2(0, texel))).r;
    float2 slope = float2(hx - h, hy - h) * 128;
    float4 c = tex2D(input, uv + slope * Refraction);
    float glint = saturate(dot(slope, float2(-0.7, -0.7))) * Sheen;
    return float4(min(c.rgb + glint * c.a, c.a), c.a);
}
