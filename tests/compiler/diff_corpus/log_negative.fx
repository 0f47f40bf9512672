// fxc's log takes |x|; GLSL log is undefined for x <= 0.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = uv.x * 2 - 1.03;
    return float4(log2(x) * 0.1 + 0.5, log(x) * 0.1 + 0.5, log10(x) * 0.1 + 0.5, 1);
}
