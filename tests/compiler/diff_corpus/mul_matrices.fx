// Products of non-square matrices, built from rows.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float3x2 a = float3x2(uv.x, 0.2, 0.3, uv.y, 0.5, 0.6);
    float2x3 b = float2x3(0.1, 0.7, uv.y, 0.4, uv.x, 0.9);
    float3x3 p = mul(a, b);
    float2x2 q = mul(b, a);
    return float4(p[0][1], p[2][2], q[1][0], q[0][0] * 0.5);
}
