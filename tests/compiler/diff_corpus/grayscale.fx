// Luminance with a strength uniform.
sampler2D input : register(s0);
float Strength : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    float g = dot(c.rgb, float3(0.299, 0.587, 0.114));
    return float4(lerp(c.rgb, g.xxx, Strength), c.a);
}
