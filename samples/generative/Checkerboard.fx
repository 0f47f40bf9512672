/// <class>CheckerboardEffect</class>
/// <description>Fills the element with a checkerboard of two colours, the usual backdrop for showing transparency.</description>

/// <summary>Size of one square, in units of the element's height.</summary>
/// <minValue>0.01</minValue>
/// <maxValue>0.5</maxValue>
/// <defaultValue>0.125</defaultValue>
float SquareSize : register(c0);

/// <summary>Colour of the first squares.</summary>
/// <defaultValue>#FFFFFFFF</defaultValue>
float4 ColorA : register(c1);

/// <summary>Colour of the other squares.</summary>
/// <defaultValue>#FFBFBFBF</defaultValue>
float4 ColorB : register(c2);

/// <summary>Width / height of the element, so the squares are square.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 cell = floor(uv * float2(AspectRatio, 1.0) / SquareSize);
    // (x + y) even or odd: frac of half the sum is 0 or 0.5.
    float odd = frac((cell.x + cell.y) * 0.5) * 2.0;
    float4 col = lerp(ColorA, ColorB, odd);
    float a = col.a * tex2D(input, uv).a;
    return float4(col.rgb * a, a);
}
