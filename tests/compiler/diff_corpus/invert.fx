// Invert premultiplied colour.
sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);
    c.rgb = c.a - c.rgb;
    return c;
}
