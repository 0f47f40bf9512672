/// <class>PaperFoldEffect</class>
/// <description>Folds the right-hand part of the picture back over itself along a vertical crease, showing the shaded back of the page.</description>

/// <summary>Horizontal position of the crease (1 means nothing is folded).</summary>
/// <minValue>0.5</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.7</defaultValue>
float FoldPosition : register(c0);

/// <summary>Colour of the back of the paper.</summary>
/// <defaultValue>#FFE8E0D0</defaultValue>
float4 BackColor : register(c1);

/// <summary>How much of the picture shows through the back of the paper.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.25</defaultValue>
float ShowThrough : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float width = 1.0 - FoldPosition;
    // The flap covers [crease - width, crease]; each point of it is the
    // mirror image of a point right of the crease.
    float mirrored_x = 2.0 * FoldPosition - uv.x;
    float on_flap = step(FoldPosition - width, uv.x) * step(uv.x, FoldPosition);
    float beyond = step(FoldPosition, uv.x);

    float4 front = tex2D(input, uv);
    float4 through = tex2D(input, float2(mirrored_x, uv.y));
    // Back of the page: paper colour with a faint mirrored picture, shaded
    // darker towards the crease where it curls.
    float shade = lerp(0.75, 1.0, saturate((FoldPosition - uv.x) / max(width, 0.0001)));
    float3 back = lerp(BackColor.rgb, through.rgb / max(through.a, 0.0001), ShowThrough) * shade;
    float4 flap = float4(back * through.a, through.a);

    float4 result = lerp(front, flap, on_flap * through.a);
    // Right of the crease the page is gone: transparent.
    return result * (1.0 - beyond);
}
