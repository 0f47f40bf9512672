/// <class>WaveEffect</class>
/// <description>Wobbles the picture with crossing sine waves, like a flag or a reflection on moving water; animate Phase.</description>

/// <summary>Displacement of the waves, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.012</defaultValue>
float Amplitude : register(c0);

/// <summary>Number of waves across the element.</summary>
/// <minValue>0.5</minValue>
/// <maxValue>30</maxValue>
/// <defaultValue>6</defaultValue>
float Frequency : register(c1);

/// <summary>Phase in radians; animate it to make the waves move.</summary>
/// <minValue>0</minValue>
/// <maxValue>6.2832</maxValue>
/// <defaultValue>0</defaultValue>
float Phase : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    const float tau = 6.2831853;
    // Horizontal shift depends on y and vertical shift on x; the slightly
    // different second frequency keeps the pattern from looking like a grid.
    float2 offset;
    offset.x = sin(uv.y * Frequency * tau + Phase);
    offset.y = sin(uv.x * Frequency * 0.8 * tau + Phase * 1.3);
    return tex2D(input, uv + offset * Amplitude);
}
