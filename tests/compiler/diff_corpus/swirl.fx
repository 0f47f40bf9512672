// Swirl: atan2 and sincos.
sampler2D input : register(s0);
float Angle : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = uv - 0.5;
    float a = atan2(d.y, d.x) + Angle * (0.5 - length(d)) * 4;
    float s, c;
    sincos(a, s, c);
    return tex2D(input, 0.5 + length(d) * float2(c, s));
}
