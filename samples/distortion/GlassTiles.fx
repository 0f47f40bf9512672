/// <class>GlassTilesEffect</class>
/// <description>Views the picture through a wall of bevelled glass blocks: each block bends the view and catches light on its edges.</description>

/// <summary>Number of glass blocks across the element's height.</summary>
/// <minValue>2</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>10</defaultValue>
float Tiles : register(c0);

/// <summary>How strongly each block bends the view.</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1</defaultValue>
float Refraction : register(c1);

/// <summary>Brightness of the highlights on the bevels.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.35</defaultValue>
float BevelLight : register(c2);

/// <summary>Width / height of the element, so the blocks are square.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 count = float2(Tiles * AspectRatio, Tiles);
    float2 local = frac(uv * count) - 0.5;
    // Each block acts like a lens that flips its piece of the view a little:
    // move the sample against the position inside the block.
    float2 sample_uv = uv - local * Refraction / count;
    float4 c = tex2D(input, sample_uv);
    // Bevel: near the block edge, light from the top-left brightens the
    // top/left faces and darkens the bottom/right ones.
    float2 edge = smoothstep(0.35, 0.5, abs(local)) * sign(local);
    float light = -(edge.x + edge.y) * BevelLight;
    // Premultiplied: the lit colour must stay within [0, alpha].
    c.rgb = clamp(c.rgb + light * c.a, 0.0, c.a);
    return c;
}
