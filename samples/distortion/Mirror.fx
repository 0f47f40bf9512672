/// <class>MirrorEffect</class>
/// <description>Reflects one side of the picture onto the other across a vertical and/or horizontal mirror line.</description>

/// <summary>Position of the mirror lines: x for the vertical line, y for the horizontal one.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 MirrorLine : register(c0);

/// <summary>Which mirrors are on: x = 1 reflects the left side onto the right, y = 1 the top onto the bottom (0 turns a mirror off).</summary>
/// <type>Vector</type>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>1,0</defaultValue>
float2 Enabled : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // Past the line, reflect: x' = line - (x - line). min() picks the
    // reflected coordinate only on the far side of the line.
    float2 reflected = min(uv, 2.0 * MirrorLine - uv);
    return tex2D(input, lerp(uv, reflected, step(0.5, Enabled)));
}
