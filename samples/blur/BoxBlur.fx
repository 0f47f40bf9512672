/// <class>BoxBlurEffect</class>
/// <description>Averages a square neighbourhood of each pixel evenly: a simple, slightly boxy-looking blur.</description>

/// <summary>Half the width of the averaged square, in pixels of the input.</summary>
/// <minValue>0</minValue>
/// <maxValue>20</maxValue>
/// <defaultValue>3</defaultValue>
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
    // A 4x4 grid of taps at -3/4, -1/4, 1/4, 3/4 of the radius covers the
    // square evenly with 16 reads, well inside ps_2_0's budget. Premultiplied
    // colour averages correctly as it is (no dark fringes at transparent edges).
    float2 stride = BlurRadius / InputSize * 0.5;
    float4 sum = 0;
    for (int y = 0; y < 4; y++)
    {
        for (int x = 0; x < 4; x++)
        {
            sum += tex2D(input, uv + (float2(x, y) - 1.5) * stride);
        }
    }
    return sum / 16.0;
}
