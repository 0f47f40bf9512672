// Pixelate: floor to cells.
sampler2D input : register(s0);
float Cells : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float n = 4 + Cells * 20;
    float2 cell = (floor(uv * n) + 0.5) / n;
    return tex2D(input, cell);
}
