// `half` values: arithmetic on them is partial precision in the .ps (_pp); the previews and the
// reference compute them as float, as D3D9 may.
sampler2D input : register(s0);
half Amount : register(c0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    half4 c = tex2D(input, uv);
    half g = dot(c.rgb, half3(0.3, 0.59, 0.11));
    return lerp(c, half4(g, g, g, c.a), Amount) * 1.5;
}
