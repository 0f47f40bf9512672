/// <class>ZoomBlurEffect</class>
/// <description>Streaks the picture outwards from a point, as if the camera zoomed in during the exposure (a telescopic blur).</description>

/// <summary>The point the streaks radiate from.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Length of the streaks as a fraction of the distance to the centre.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.12</defaultValue>
float BlurAmount : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Sample the picture at 16 scales between 1 and 1 - BlurAmount around
    // the centre: far from it the scales differ more, so streaks grow
    // longer towards the edges, as in a real zoom.
    float2 d = uv - Center;
    float4 sum = 0;
    for (int i = 0; i < 16; i++)
    {
        float scale = 1.0 - BlurAmount * (i / 15.0);
        sum += tex2D(input, Center + d * scale);
    }
    return sum / 16.0;
}
