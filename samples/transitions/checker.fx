/// <class>CheckerTransitionEffect</class>
/// <description>The second picture appears square by square in a checkerboard, the white squares first.</description>

// A transition from input (s0, the picture shown now) to Texture2 (s1, the picture that
// replaces it). Animate Progress from 0 (only input) to 1 (only Texture2).
// Both inputs are premultiplied; mixing premultiplied colours with lerp keeps alpha right.

/// <summary>How far the transition has got: 0 shows input, 1 shows Texture2.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Progress : register(c0);

/// <summary>Squares across the picture.</summary>
/// <minValue>2</minValue>
/// <maxValue>32</maxValue>
/// <defaultValue>8</defaultValue>
float Squares : register(c1);

sampler2D input : register(s0);
sampler2D Texture2 : register(s1);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 cell = floor(uv * Squares);
    float parity = frac((cell.x + cell.y) * 0.5) * 2;
    // The first half of the transition fills one colour of square, the second half the other;
    // each square fills from its left edge.
    float local = frac(uv.x * Squares);
    float phase = saturate(Progress * 2 - parity);
    float reveal = step(local, phase);
    return lerp(tex2D(input, uv), tex2D(Texture2, uv), reveal);
}
