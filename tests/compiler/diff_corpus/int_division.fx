// Integer / and % truncate toward zero, negatives included; glslang writes GLSL %, undefined for negatives.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    int a = int(floor(uv.x * 16)) - 8;
    int b = int(floor(uv.y * 4)) + 2;
    return float4((a / b) * 0.1 + 0.5, (a % b) * 0.1 + 0.5, (-a % 3) * 0.1 + 0.5, 1);
}
