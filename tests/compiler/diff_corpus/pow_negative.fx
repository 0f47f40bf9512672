// fxc: pow(x, y) = exp2(y * log2(|x|)); GLSL pow is undefined for x < 0.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = uv.x * 2 - 1;
    return float4(pow(x, 2.0), pow(x, 3.0), uv.y, 1);
}
