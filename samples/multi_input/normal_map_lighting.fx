/// <class>NormalMapLightingEffect</class>
/// <description>Lights the input as a bumpy surface: a normal map gives each pixel's slope, a movable light gives diffuse shading and a specular glint.</description>

// Normal maps store a unit normal per pixel as colour: rgb = normal * 0.5 + 0.5, with blue
// pointing out of the picture. Diffuse light is N.L (Lambert), the glint Blinn-Phong's
// (N.H)^Shininess with H halfway between the light and the viewer (straight on, (0, 0, 1)).

/// <summary>Position of the light over the picture (x, y) and its height above it (z).</summary>
/// <minValue>0,0,0.05</minValue>
/// <maxValue>1,1,1</maxValue>
/// <defaultValue>0.3,0.25,0.35</defaultValue>
float3 LightPosition : register(c0);

/// <summary>Light that reaches every pixel regardless of slope.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.25</defaultValue>
float Ambient : register(c1);

/// <summary>Strength of the specular glint.</summary>
/// <minValue>0</minValue>
/// <maxValue>2</maxValue>
/// <defaultValue>0.6</defaultValue>
float Specular : register(c2);

/// <summary>Sharpness of the glint (higher = smaller, shinier).</summary>
/// <minValue>1</minValue>
/// <maxValue>128</maxValue>
/// <defaultValue>24</defaultValue>
float Shininess : register(c3);

sampler2D input : register(s0);
/// <summary>The normal map (rgb = normal * 0.5 + 0.5).</summary>
sampler2D NormalMap : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 n = normalize(tex2D(NormalMap, uv).rgb * 2 - 1);
    // Picture y grows downwards, the map's green grows upwards: flip it.
    n.y = -n.y;
    float3 toLight = normalize(LightPosition - float3(uv, 0));
    float diffuse = saturate(dot(n, toLight));
    float3 halfway = normalize(toLight + float3(0, 0, 1));
    float glint = pow(saturate(dot(n, halfway)), Shininess) * Specular;
    // Shading scales the premultiplied colour; the glint is light added on top. A premultiplied
    // channel may not exceed alpha, so clamp to it.
    return float4(min(c.rgb * (Ambient + diffuse) + glint * c.a, c.a), c.a);
}
