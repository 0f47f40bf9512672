// fxc: sqrt(x) = rcp(rsq(|x|)); GLSL sqrt is undefined for x < 0.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = uv.x * 2 - 1;
    return float4(sqrt(x), rsqrt(x + 2) * 0.5, sqrt(0 * uv.y), 1);
}
