/// <class>PoissonDiskBlurEffect</class>
/// <description>A round, soft-edged blur from twelve taps scattered irregularly over a disc, so no grid pattern shows (lens-like bokeh).</description>

/// <summary>Radius of the disc, in pixels of the input.</summary>
/// <minValue>0</minValue>
/// <maxValue>30</maxValue>
/// <defaultValue>5</defaultValue>
float BlurRadius : register(c0);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c1);

sampler2D input : register(s0);

// Points in the unit disc no two of which are closer than about 0.4
// (a Poisson-disc pattern): even coverage without regular structure.
static const float2 Disc[12] =
{
    float2(-0.326, -0.406), float2(-0.840, -0.074), float2(-0.696,  0.457),
    float2(-0.203,  0.621), float2( 0.962, -0.195), float2( 0.473, -0.480),
    float2( 0.519,  0.767), float2( 0.185, -0.893), float2( 0.507,  0.064),
    float2( 0.896,  0.412), float2(-0.322, -0.933), float2(-0.792, -0.598)
};

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 scale = BlurRadius / InputSize;
    float4 sum = tex2D(input, uv);
    for (int i = 0; i < 12; i++)
    {
        sum += tex2D(input, uv + Disc[i] * scale);
    }
    return sum / 13.0;
}
