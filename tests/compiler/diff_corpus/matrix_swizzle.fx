// Matrix element selections; glslang has no matrix swizzles ("Missing functionality").
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float3x3 m = float3x3(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, uv.x);
    float2 d = m._11_22;
    return float4(d, m._m21, m._33);
}
