/// <class>TiltShiftEffect</class>
/// <description>Keeps a horizontal band sharp and blurs more and more above and below it, which makes real scenes look like miniature models.</description>
/// <profile>ps_3_0</profile>

/// <summary>Vertical position of the sharp band (0 top, 1 bottom).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.55</defaultValue>
float FocusCenter : register(c0);

/// <summary>Height of the sharp band, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.15</defaultValue>
float FocusWidth : register(c1);

/// <summary>Largest blur radius, reached at the top and bottom edges, in pixels of the input.</summary>
/// <minValue>0</minValue>
/// <maxValue>30</maxValue>
/// <defaultValue>8</defaultValue>
float MaxBlur : register(c2);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // The blur radius grows linearly with the distance from the band.
    float distance_out = max(abs(uv.y - FocusCenter) - FocusWidth * 0.5, 0.0);
    float radius = MaxBlur * saturate(distance_out * 2.0);
    float2 stride = radius / InputSize / 3.0;
    // A 7x7 Gaussian-weighted grid, as in the Gaussian blur, scaled per pixel.
    float4 sum = 0;
    float total = 0;
    for (int y = -3; y <= 3; y++)
    {
        for (int x = -3; x <= 3; x++)
        {
            float w = exp(-(x * x + y * y) / 4.5);
            sum += w * tex2Dlod(input, float4(uv + float2(x, y) * stride, 0, 0));
            total += w;
        }
    }
    return sum / total;
}
