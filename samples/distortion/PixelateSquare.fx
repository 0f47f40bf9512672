/// <class>PixelateEffect</class>
/// <description>Breaks the picture into big square-ish blocks of flat colour, like an extreme close-up of a low-resolution screen.</description>

/// <summary>Number of blocks across and down the element.</summary>
/// <type>Size</type>
/// <minValue>2,2</minValue>
/// <maxValue>200,200</maxValue>
/// <defaultValue>40,30</defaultValue>
float2 BlockCount : register(c0);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Every pixel of a block samples the block's centre.
    float2 cell = floor(uv * BlockCount) + 0.5;
    return tex2D(input, cell / BlockCount);
}
