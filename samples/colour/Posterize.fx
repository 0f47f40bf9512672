/// <class>PosterizeEffect</class>
/// <description>Reduces each colour channel to a few levels, like a screen print with a limited palette.</description>

/// <summary>Number of levels per channel.</summary>
/// <minValue>2</minValue>
/// <maxValue>16</maxValue>
/// <defaultValue>5</defaultValue>
float Levels : register(c0);

/// <summary>Gamma applied before quantising; values above 1 give more levels to the shadows.</summary>
/// <minValue>0.3</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1</defaultValue>
float Gamma : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // Quantising is not linear: it must see straight colour.
    float3 rgb = pow(saturate(c.rgb / max(c.a, 0.0001)), 1.0 / Gamma);
    float steps = max(Levels - 1.0, 1.0);
    // Round to the nearest of the levels 0, 1/steps, ..., 1.
    rgb = floor(rgb * steps + 0.5) / steps;
    rgb = pow(rgb, Gamma);
    return float4(rgb * c.a, c.a);
}
