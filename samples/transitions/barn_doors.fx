/// <class>BarnDoorsTransitionEffect</class>
/// <description>The input opens like a pair of barn doors, sliding apart from the middle to show the second picture.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>0 for doors that open sideways, 1 for doors that open up and down.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float Vertical : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float vertical = step(0.5, Vertical);
    float along = lerp(uv.x, uv.y, vertical);
    // Each door slides outwards by Progress / 2; find where its content now comes from.
    float side = along < 0.5 ? -1 : 1;
    float source = along - side * Progress * 0.5;
    // The door still covers this pixel if its content comes from its own half.
    float onDoor = step(0, (source - 0.5) * side);
    float2 q = lerp(float2(source, uv.y), float2(uv.x, source), vertical);
    return lerp(tex2D(Texture2, uv), tex2D(input, q), onDoor);
}
