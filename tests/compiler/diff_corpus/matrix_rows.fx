// Constructors fill rows, m[i] is row i, uniform matrix columns come from registers.
float2x4 M : register(c2);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2x2 r = float2x2(uv, 1 - uv);
    float4 row = M[1];
    return float4(r[1], row.y, M[0].w * uv.x);
}
