// fmod keeps the sign of x (fxc); glslang writes GLSL mod, which floors.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = uv.x * 4 - 2;
    return float4(fmod(x, 0.75) + 0.5, fmod(-uv.y, 0.3) + 0.5, 0, 1);
}
