// A colour uniform tints; a bool-ish float selects a channel swap.
sampler2D input : register(s0);
float4 Tint : register(c1);
float Swap : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv) * Tint;
    return Swap > 0.5 ? c.bgra : c;
}
