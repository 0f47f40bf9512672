// A horizontal blur: a constant-bounded loop over a static const weight table.
sampler2D input : register(s0);
float Radius : register(c0);
static const float W[5] = { 0.06, 0.24, 0.4, 0.24, 0.06 };
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 sum = 0;
    for (int i = 0; i < 5; i++)
        sum += W[i] * tex2D(input, uv + float2((i - 2) * Radius * 0.02, 0));
    return sum;
}
