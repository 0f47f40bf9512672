/// <class>MandelbrotEffect</class>
/// <description>Draws the Mandelbrot set with smooth, banded colouring of the escape time; pan with Center and dive in with Zoom.</description>
/// <profile>ps_3_0</profile>

/// <summary>Point of the complex plane at the middle of the element (x real, y imaginary).</summary>
/// <type>Vector</type>
/// <minValue>-2,-1.5</minValue>
/// <maxValue>1,1.5</maxValue>
/// <defaultValue>-0.6,0</defaultValue>
float2 Center : register(c0);

/// <summary>Magnification: 1 shows about 2.6 units of the plane across the height.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>10000</maxValue>
/// <defaultValue>1</defaultValue>
float Zoom : register(c1);

/// <summary>How many colour cycles per 100 iterations.</summary>
/// <minValue>0.1</minValue>
/// <maxValue>10</maxValue>
/// <defaultValue>2.5</defaultValue>
float ColorCycles : register(c2);

/// <summary>Width / height of the element, so the set is not stretched.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 c = Center + (uv - 0.5) * float2(AspectRatio, 1.0) * 2.6 / Zoom;
    float2 z = 0;
    float n = 0;
    float escaped = 0;
    // z <- z^2 + c until |z| > 16 (a large bailout makes the smooth count accurate).
    for (int i = 0; i < 128; i++)
    {
        z = float2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
        if (dot(z, z) > 256.0)
        {
            escaped = 1;
            break;
        }
        n += 1;
    }
    // Continuous escape time: subtract how far past the bailout the last
    // step overshot, n + 1 - log2(log2 |z|), so the colour has no steps.
    float smooth_n = n + 1.0 - log2(log2(max(dot(z, z), 1.0001)) * 0.5);
    float t = smooth_n / 100.0 * ColorCycles;
    // A cosine palette: three phase-shifted waves for r, g and b.
    float3 rgb = 0.5 + 0.5 * cos(6.2831853 * (t + float3(0.0, 0.15, 0.35)));
    rgb *= escaped;
    float a = tex2D(input, uv).a;
    return float4(rgb * a, a);
}
