/// <class>VignetteEffect</class>
/// <description>Darkens (or tints) the picture towards its edges, drawing the eye to the centre like an old lens.</description>

/// <summary>Centre of the bright area.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Distance from the centre (in uv units) where the darkening starts.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.3</defaultValue>
float Radius : register(c1);

/// <summary>Width of the transition from clear to fully dark.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.45</defaultValue>
float Softness : register(c2);

/// <summary>How dark the edges get (0 none, 1 fully the vignette colour).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.75</defaultValue>
float Strength : register(c3);

/// <summary>Colour the edges fade to.</summary>
/// <defaultValue>#FF000000</defaultValue>
float4 VignetteColor : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float t = smoothstep(Radius, Radius + Softness, distance(uv, Center)) * Strength;
    // Mixing towards a colour scaled by the pixel's own alpha keeps
    // transparent areas transparent.
    c.rgb = lerp(c.rgb, VignetteColor.rgb * c.a, t);
    return c;
}
