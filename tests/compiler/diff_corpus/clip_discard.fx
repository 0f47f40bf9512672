// clip discards pixels where any component is negative.
sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    clip(float2(uv.x - 0.3, 0.7 - uv.y));
    return tex2D(input, uv);
}
