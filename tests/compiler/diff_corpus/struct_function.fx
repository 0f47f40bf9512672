// Structs, user functions, out and inout parameters.
struct Wave { float amp; float2 dir; };
float shade(Wave w, float2 p, out float phase) { phase = dot(p, w.dir); return w.amp * sin(phase * 12); }
void brighten(inout float3 c, float k) { c = c * (1 + k); }
float4 main(float2 uv : TEXCOORD) : COLOR
{
    Wave w = { 0.25, float2(0.6, 0.8) };
    float phase;
    float s = shade(w, uv, phase);
    float3 c = float3(uv, 0.5);
    brighten(c, s);
    return float4(c * 0.5, frac(phase));
}
