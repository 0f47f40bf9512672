sampler2D input : register(s0);
float Amount : register(c0);
float2 Center : register(c1);
float3x3 Warp : register(c2);
static const float Weights[3] = { 0.25, 0.5, 0.25 };
float4 main(float2 uv : TEXCOORD, float2 pos : VPOS) : COLOR
{
    float4 c = tex2D(input, uv);
    float s, k;
    sincos(uv.x * 6.2831853, s, k);
    float acc = 0;
    for (int i = 0; i < 3; i++) acc += Weights[i] * tex2D(input, uv + float2(i, 0) / 512).r;
    float f = 1 + 1.0 / 2048;
    f++;
    float3 w = mul(float3(uv, 1), Warp);
    int n = int(pos.x) % 7;
    c.rgb = lerp(c.rgb, float3(acc, s * k, pow(abs(w.x), Amount)), smoothstep(0, 1, distance(uv, Center)));
    return c * fmod(f, 0.75) + n * 0.001 + sqrt(w.y) + round(w.z);
}
