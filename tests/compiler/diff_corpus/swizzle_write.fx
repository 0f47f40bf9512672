// Swizzle writes, compound assignment and post-increment.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = 0;
    c.zx = uv;
    c.y += c.x * 0.5;
    float k = 0;
    float old = k++;
    c.w = old + k;
    return c;
}
