// Ripple displacement: sin, cos, length.
sampler2D input : register(s0);
float Phase : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = uv - 0.5;
    float r = length(d);
    float2 off = d / max(r, 0.001) * sin(r * 30 - Phase * 6) * 0.02;
    return tex2D(input, uv + off) * (0.75 + 0.25 * cos(r * 10));
}
