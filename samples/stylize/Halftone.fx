/// <class>HalftoneEffect</class>
/// <description>Prints the picture as a screen of dots on a rotated grid, bigger dots where it is darker, like a newspaper photo.</description>

/// <summary>Distance between dot centres, in units of the element's height.</summary>
/// <minValue>0.004</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.03</defaultValue>
float DotSpacing : register(c0);

/// <summary>Angle of the screen in degrees (printers use 45 for black).</summary>
/// <minValue>0</minValue>
/// <maxValue>90</maxValue>
/// <defaultValue>45</defaultValue>
float ScreenAngle : register(c1);

/// <summary>Colour of the ink.</summary>
/// <defaultValue>#FF141414</defaultValue>
float4 InkColor : register(c2);

/// <summary>Colour of the paper.</summary>
/// <defaultValue>#FFF5F0E6</defaultValue>
float4 PaperColor : register(c3);

/// <summary>Width / height of the element, so the dots are round.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c4);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 aspect = float2(AspectRatio, 1.0);
    float s;
    float c;
    sincos(radians(ScreenAngle), s, c);
    // Position in the rotated screen, in units of the dot spacing.
    float2 p = uv * aspect / DotSpacing;
    float2 q = float2(p.x * c + p.y * s, -p.x * s + p.y * c);
    float2 cell = floor(q) + 0.5;
    // Colour is sampled once per dot, at the dot's centre (rotated back).
    float2 centre = float2(cell.x * c - cell.y * s, cell.x * s + cell.y * c) * DotSpacing / aspect;
    float4 src = tex2D(input, centre);
    float luma = dot(src.rgb / max(src.a, 0.0001), float3(0.299, 0.587, 0.114));
    // A dot of radius r covers pi r^2 of the unit cell; choose r so the ink
    // coverage equals the darkness (past r = 0.5 neighbours merge, as in print).
    float radius = sqrt((1.0 - luma) / 3.14159265);
    float dist = length(q - cell);
    // About one pixel of anti-aliasing at typical sizes.
    float ink = 1.0 - smoothstep(radius - 0.08, radius + 0.08, dist);
    float4 pixel = tex2D(input, uv);
    float3 rgb = lerp(PaperColor.rgb, InkColor.rgb, ink);
    return float4(rgb * pixel.a, pixel.a);
}
