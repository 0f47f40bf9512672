// A constant-folded float remainder: 1.5 % 1.0 is 0.5; glslang folds it to 1.5.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    return float4(1.5 % 1.0, uv, 1);
}
