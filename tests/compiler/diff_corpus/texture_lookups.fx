// tex2Dlod, tex2Dbias and tex2Dproj on level 0. ps_3_0.
sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 a = tex2Dlod(input, float4(uv, 0, 0));
    float4 b = tex2Dbias(input, float4(uv.yx, 0, 0));
    float4 c = tex2Dproj(input, float4(uv * 0.5, 0, 0.5));
    return float4(a.r, b.g, c.b, 1);
}
