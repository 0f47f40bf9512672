/// <class>Lesson12TwoPictureEffect</class>
/// <description>Lesson 12: multiple inputs. Mixes the input with a second picture, using a third one as the mask that decides where each shows.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 12 - More than one input
// ---------------------------------------------------------------------------------------------
// Samplers s1, s2 and s3 (up to s7 in ps_3_0) can bring in more pictures. Each extra sampler
// becomes a Brush property of the effect class: give it an ImageBrush with a picture, a
// VisualBrush with live content, anything. The element itself is still in s0.
//
// WPF stretches every input to the size of the element, so the same uv addresses the same
// relative place in all of them. Like the element, every extra input arrives premultiplied.
//
// Here a mask picture's brightness chooses, pixel by pixel, between the element and the
// second picture. lerp() of two premultiplied colours is itself correctly premultiplied.
// ---------------------------------------------------------------------------------------------

/// <summary>Shifts the mask's threshold: higher shows more of the second picture.</summary>
/// <minValue>-1</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float Bias : register(c0);

sampler2D input : register(s0);
/// <summary>The picture shown where the mask is bright.</summary>
sampler2D Overlay : register(s1);
/// <summary>A greyscale mask: black shows the input, white the overlay.</summary>
sampler2D Mask : register(s2);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 a = tex2D(input, uv);
    float4 b = tex2D(Overlay, uv);
    float m = saturate(tex2D(Mask, uv).r + Bias);
    return lerp(a, b, m);
}
