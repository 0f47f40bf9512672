/// <class>TintEffect</class>
/// <description>Multiplies the picture by a colour, as if seen through tinted glass.</description>

/// <summary>The colour of the glass.</summary>
/// <defaultValue>#FFFFB070</defaultValue>
float4 Tint : register(c0);

/// <summary>How much of the tint to apply.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.8</defaultValue>
float Amount : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Multiplying premultiplied colour by a constant stays premultiplied.
    float4 c = tex2D(input, uv);
    c.rgb *= lerp(float3(1.0, 1.0, 1.0), Tint.rgb, Amount);
    return c;
}
