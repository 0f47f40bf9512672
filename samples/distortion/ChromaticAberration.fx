/// <class>ChromaticAberrationEffect</class>
/// <description>Splits the colours towards the edges of the picture, like a cheap lens that focuses red, green and blue at slightly different sizes.</description>

/// <summary>Optical centre; the fringes grow with the distance from it.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Relative size difference between red and blue (green lies between).</summary>
/// <minValue>-0.1</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.02</defaultValue>
float Strength : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = uv - Center;
    // Each channel is the picture scaled by its own factor around the centre.
    float4 r = tex2D(input, Center + d * (1.0 - Strength));
    float4 g = tex2D(input, uv);
    float4 b = tex2D(input, Center + d * (1.0 + Strength));
    // Premultiplied channels can be mixed directly; alpha is the widest of the three.
    return float4(r.r, g.g, b.b, max(g.a, max(r.a, b.a)));
}
