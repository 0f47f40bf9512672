// mul(M, v): v is a column vector; M a 3x2 uniform (column_major registers).
float3x2 Warp : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float3 p = mul(Warp, uv);
    return float4(frac(p), 1);
}
