// Float % truncates like fmod; glslang floors.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = (uv.x - 0.5) * 3;
    return float4(x % 0.7 + 0.5, (uv.y * -2) % 0.45 + 0.5, 0, 1);
}
