// A colour matrix: mul(colour, M) treats the colour as a row vector.
sampler2D input : register(s0);
float4x4 ColorMatrix : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    return saturate(mul(c, ColorMatrix));
}
