/// <class>HeatHazeEffect</class>
/// <description>Shimmering air above a hot road: the picture wavers in small rising ripples that are strongest at the bottom; animate Time.</description>

/// <summary>Animation time in seconds.</summary>
/// <minValue>0</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>1.5</defaultValue>
float Time : register(c0);

/// <summary>Largest displacement, in uv units.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.05</maxValue>
/// <defaultValue>0.006</defaultValue>
float Strength : register(c1);

/// <summary>Size of the ripples (more means finer).</summary>
/// <minValue>5</minValue>
/// <maxValue>200</maxValue>
/// <defaultValue>60</defaultValue>
float Frequency : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Two sine waves, one rising with time and one bent by x, multiply into
    // an irregular cell pattern that drifts upwards.
    float rise = uv.y * Frequency + Time * 4.0;
    float wobble = sin(rise + sin(uv.x * Frequency * 0.7) * 2.0);
    float sway = sin(uv.x * Frequency * 0.5 - Time * 1.7);
    // Hot air is near the ground: full strength at the bottom edge.
    float amount = Strength * uv.y;
    return tex2D(input, uv + float2(wobble * sway, wobble) * amount);
}
