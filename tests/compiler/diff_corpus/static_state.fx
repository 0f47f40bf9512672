// Static locals, static globals, && evaluating its side effects. ps_3_0.
static float Scale = 0.1;
static int calls = 0;
bool touch(bool r) { calls++; return r; }
float counter() { static float n = 0; n += Scale; return n; }
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float a = counter();
    float b = counter();
    bool t = uv.x < 0.5 && touch(true);
    return float4(a, b, t, calls * 0.25);
}
