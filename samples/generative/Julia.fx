/// <class>JuliaEffect</class>
/// <description>Draws a Julia set, the Mandelbrot set's cousin where the constant is fixed and the starting point varies; move Constant to reshape it.</description>
/// <profile>ps_3_0</profile>

/// <summary>The constant c of z^2 + c (x real, y imaginary); points near the Mandelbrot set's edge give the richest shapes.</summary>
/// <type>Vector</type>
/// <minValue>-1,-1</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>-0.8,0.156</defaultValue>
float2 Constant : register(c0);

/// <summary>Point of the plane at the middle of the element.</summary>
/// <type>Vector</type>
/// <minValue>-2,-2</minValue>
/// <maxValue>2,2</maxValue>
/// <defaultValue>0,0</defaultValue>
float2 Center : register(c1);

/// <summary>Magnification: 1 shows about 3 units of the plane across the height.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>10000</maxValue>
/// <defaultValue>1</defaultValue>
float Zoom : register(c2);

/// <summary>Colour of the inside of the set.</summary>
/// <defaultValue>#FF0B0B1A</defaultValue>
float4 InsideColor : register(c3);

/// <summary>Width / height of the element, so the set is not stretched.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 z = Center + (uv - 0.5) * float2(AspectRatio, 1.0) * 3.0 / Zoom;
    float n = 0;
    float escaped = 0;
    for (int i = 0; i < 160; i++)
    {
        z = float2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + Constant;
        if (dot(z, z) > 256.0)
        {
            escaped = 1;
            break;
        }
        n += 1;
    }
    float smooth_n = n + 1.0 - log2(log2(max(dot(z, z), 1.0001)) * 0.5);
    // Fast escapes are dark blue, slow ones glow orange to white.
    float t = saturate(sqrt(smooth_n / 160.0));
    float3 outside = lerp(float3(0.02, 0.05, 0.2), float3(1.0, 0.55, 0.1), saturate(t * 2.0));
    outside = lerp(outside, float3(1.0, 1.0, 0.9), saturate(t * 2.0 - 1.0));
    float3 rgb = lerp(InsideColor.rgb, outside, escaped);
    float a = tex2D(input, uv).a;
    return float4(rgb * a, a);
}
