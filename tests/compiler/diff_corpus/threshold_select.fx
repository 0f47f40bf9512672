// Vector conditions select per component; step and smoothstep.
sampler2D input : register(s0);
float Level : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float3 hi = c.rgb > Level ? 1 - c.rgb : c.rgb;
    return float4(hi * step(0.2, uv.x) + smoothstep(0.3, 0.7, uv.y) * 0.1, 1);
}
