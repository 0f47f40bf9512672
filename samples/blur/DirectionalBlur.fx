/// <class>DirectionalBlurEffect</class>
/// <description>Smears the picture along one direction, like a photo of something moving fast (motion blur).</description>

/// <summary>Direction of the motion in degrees (0 is to the right, 90 downwards).</summary>
/// <minValue>0</minValue>
/// <maxValue>360</maxValue>
/// <defaultValue>20</defaultValue>
float Angle : register(c0);

/// <summary>Length of the smear in pixels of the input.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>12</defaultValue>
float BlurLength : register(c1);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float s;
    float c;
    sincos(radians(Angle), s, c);
    // 15 evenly spaced taps along the line, centred on the pixel.
    float2 stride = float2(c, s) * BlurLength / InputSize / 14.0;
    float4 sum = 0;
    for (int i = -7; i <= 7; i++)
    {
        sum += tex2D(input, uv + stride * i);
    }
    return sum / 15.0;
}
