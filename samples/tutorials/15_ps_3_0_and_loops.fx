/// <class>Lesson15BoxBlurEffect</class>
/// <description>Lesson 15: ps_3_0 and loops. A blur whose number of samples is a parameter, something only ps_3_0 can do.</description>
/// <profile>ps_3_0</profile>

// ---------------------------------------------------------------------------------------------
// Lesson 15 - Beyond ps_2_0: shader model 3 and loops
// ---------------------------------------------------------------------------------------------
// The `/// <profile>ps_3_0</profile>` tag at the top tells Shazzam to compile this file for
// ps_3_0, whatever default the Settings panel's target (or shazzam-compile's --profile) gives;
// a file without the tag is compiled for that default, usually ps_2_0. Silverlight and WPF 3.5
// only run ps_2_0, which allows 64 arithmetic and 32 texture instructions, 32 constant
// registers and no real loops or branches (loops are unrolled, so their count must be a
// compile-time constant). WPF 4 and later also run ps_3_0:
//   - 512 instruction slots and 224 constant registers,
//   - real dynamic branching and loops whose count comes from a parameter,
//   - int and bool parameters (i and b registers), tex2Dlod, ddx/ddy, the VPOS semantic.
// If an effect does not fit ps_2_0, switch to ps_3_0 - as long as no Silverlight or WPF 3.5
// application needs it.
//
// This blur averages (2 * Radius + 1)^2 samples. Radius is a parameter, so the loop bound is
// only known when the shader runs: a dynamic loop. The `[loop]` attribute asks the compiler
// to keep it a loop rather than unroll it; the bound of 8 caps the work (and keeps the
// compiler able to prove the loop ends).
// ---------------------------------------------------------------------------------------------

/// <summary>Blur radius in samples (each direction).</summary>
/// <minValue>0</minValue>
/// <maxValue>8</maxValue>
/// <defaultValue>3</defaultValue>
float Radius : register(c0);

/// <summary>Distance between samples, as a fraction of the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.02</maxValue>
/// <defaultValue>0.004</defaultValue>
float Spacing : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    int r = (int)min(Radius, 8);
    float4 sum = 0;
    float count = 0;
    [loop]
    for (int y = -r; y <= r; y++)
    {
        [loop]
        for (int x = -r; x <= r; x++)
        {
            sum += tex2Dlod(input, float4(uv + float2(x, y) * Spacing, 0, 0));
            count += 1;
        }
    }
    // Averaging premultiplied colours is correct as it is: no un-premultiplying needed.
    return sum / count;
}
