// round, trunc, frac, sign of negative values (never exact ties here).
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = (uv.x - 0.5) * 7.3;
    return float4(round(x) * 0.1 + 0.5, trunc(x) * 0.1 + 0.5, frac(x), sign(x) * 0.25 + 0.5);
}
