/// <class>EmbossEffect</class>
/// <description>Turns the picture into a grey relief, as if pressed into metal and lit from one side.</description>

/// <summary>Depth of the relief.</summary>
/// <minValue>0</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>3</defaultValue>
float Amount : register(c0);

/// <summary>Direction the light comes from, in degrees (0 from the right, 90 from below).</summary>
/// <minValue>0</minValue>
/// <maxValue>360</maxValue>
/// <defaultValue>225</defaultValue>
float LightAngle : register(c1);

/// <summary>Distance between the two samples compared, in pixels of the input.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>5</maxValue>
/// <defaultValue>1.5</defaultValue>
float Width : register(c2);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float s;
    float c;
    sincos(radians(LightAngle), s, c);
    float2 offset = float2(c, s) * Width / InputSize;
    float4 centre = tex2D(input, uv);
    // The slope of the brightness along the light direction: a surface
    // rising towards the light is lit, one falling away is in shadow.
    float4 towards = tex2D(input, uv + offset);
    float4 away = tex2D(input, uv - offset);
    const float3 luma = float3(0.299, 0.587, 0.114);
    float slope = dot(towards.rgb - away.rgb, luma);
    float grey = saturate(0.5 + slope * Amount);
    return float4(grey.xxx * centre.a, centre.a);
}
