/// <class>DissolveBlendEffect</class>
/// <description>Dissolve blend mode: each grain shows either the top layer at full strength or the base layer, at random, with Opacity setting the share of top-layer grains.</description>

// Photoshop's "Dissolve" blend mode as a two-input effect.
// input (s0) is the top (blend) layer, BaseLayer (s1) the layer underneath; both arrive
// premultiplied, as WPF delivers every sampler.
//
// Dissolve does not mix colours: a pseudo-random value r in [0, 1) per grain decides whether the
// top layer is drawn there (r < Opacity) or left out. Where it is drawn the normal formula applies
// with B(Cb, Cs) = Cs, which premultiplied is plain source-over:
//   rgb = S.rgb + (1 - as) * B.rgb
//   a   = as + ab * (1 - as)
// so a half-transparent top pixel still lets the base show through, as in Photoshop.

/// <summary>Share of the grains where the top layer is drawn.</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.5</defaultValue>
float Opacity : register(c0);

/// <summary>Grains across the image (a grain per pixel needs the image's width).</summary>
/// <minValue>16</minValue>
/// <maxValue>1024</maxValue>
/// <defaultValue>320</defaultValue>
float Grains : register(c1);

sampler2D input : register(s0);
sampler2D BaseLayer : register(s1);

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float mod1021(float x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float scramble(float x) { return mod1021(mod1021(x * 77.0) * x + x); }
// A value in [0, 1) per whole-numbered grain.
float Random(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 top = tex2D(input, uv);
    float4 base = tex2D(BaseLayer, uv);
    float keep = step(Random(floor(uv * Grains)), Opacity - 0.0001);
    top *= keep;
    return top + (1 - top.a) * base;
}
