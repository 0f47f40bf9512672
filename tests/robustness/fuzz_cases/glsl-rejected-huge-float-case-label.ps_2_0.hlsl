float4 main(float2 : TEXCOORD) : COLOR
{
    float x = 0;
    int k = (x * 8);
    switch (k)
    {
        case 3.4e38f:;
    }
    return x;
}