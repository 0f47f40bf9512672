// A data-dependent while loop, capped by the compiler. ps_3_0.
sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = uv.x;
    int n = 0;
    while (x < 1 && n < 50) { x += 0.0625; n++; }
    return float4(n / 50.0, x * 0.5, tex2D(input, uv).g, 1);
}
