/// <class>GaussianBlurEffect</class>
/// <description>A smooth, natural-looking blur that weights each neighbour by a bell curve of its distance (a 7x7 Gaussian kernel).</description>
/// <profile>ps_3_0</profile>

/// <summary>Blur radius in pixels of the input; the kernel's standard deviation is half of it.</summary>
/// <minValue>0</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>4</defaultValue>
float BlurRadius : register(c0);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // One pass cannot be separable, so this is the full 2D kernel: 49 taps
    // spaced a third of the radius apart, out to three standard deviations.
    // The weight exp(-k^2 / 2 sigma^2) with sigma = 1.5 taps is the same for
    // every pixel; the sum of weights normalises.
    float2 stride = BlurRadius / InputSize / 3.0;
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
