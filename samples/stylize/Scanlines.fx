/// <class>ScanlinesEffect</class>
/// <description>Imitates an old CRT monitor: dark gaps between horizontal scan lines, a faint RGB phosphor mask and a slight bloom of bright lines.</description>

/// <summary>Number of scan lines down the element.</summary>
/// <minValue>20</minValue>
/// <maxValue>1200</maxValue>
/// <defaultValue>120</defaultValue>
float LineCount : register(c0);

/// <summary>Darkness of the gaps between lines.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.55</defaultValue>
float LineDarkness : register(c1);

/// <summary>Strength of the red/green/blue phosphor stripes.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.25</defaultValue>
float MaskStrength : register(c2);

/// <summary>Size of the input in pixels (WPF does not tell a shader its size); one pixel is 1/InputSize in uv.</summary>
/// <type>Size</type>
/// <minValue>1,1</minValue>
/// <maxValue>4096,4096</maxValue>
/// <defaultValue>512,384</defaultValue>
float2 InputSize : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    // A line's profile across its height: bright in the middle, dark at the
    // gap, shaped by a squared cosine.
    float phase = frac(uv.y * LineCount);
    float profile = sin(phase * 3.14159265);
    profile *= profile;
    // Bright lines bleed into the gap (phosphor bloom): lighter gaps there.
    float luma = dot(c.rgb, float3(0.299, 0.587, 0.114));
    float darken = LineDarkness * (1.0 - profile) * (1.0 - 0.5 * luma);
    // Aperture-grille mask: every third pixel column favours R, G or B.
    float column = frac(floor(uv.x * InputSize.x) / 3.0);
    float3 mask = float3(step(column, 0.3), step(0.3, column) * step(column, 0.6), step(0.6, column));
    float3 tint = lerp(float3(1.0, 1.0, 1.0), 0.6 + 0.8 * mask, MaskStrength);
    c.rgb = min(c.rgb * (1.0 - darken) * tint, c.a);
    return c;
}
