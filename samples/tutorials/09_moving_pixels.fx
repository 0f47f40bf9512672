/// <class>Lesson09WavyEffect</class>
/// <description>Lesson 9: distortion. Moves pixels around by reading the input somewhere else, here along a sine wave.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 9 - Distortion: reading from somewhere else
// ---------------------------------------------------------------------------------------------
// A pixel shader cannot *push* a pixel to another place: it can only decide the colour of the
// pixel it was called for. To move the picture, it *pulls*: it reads the input at a different
// position. Reading at uv + (0.1, 0) makes every pixel show what is 10% to its right, so the
// picture appears to slide to the left. Every distortion effect (waves, ripples, swirls,
// magnifiers, lens effects) is a formula for "where do I read from?".
//
// Reading outside 0..1 gives whatever the sampler's address mode says (WPF gives transparent
// or the edge colour depending on the renderer), so good distortions keep their offsets small
// or fade them out towards the border.
// ---------------------------------------------------------------------------------------------

/// <summary>Number of waves down the picture.</summary>
/// <minValue>0</minValue>
/// <maxValue>30</maxValue>
/// <defaultValue>8</defaultValue>
float Frequency : register(c0);

/// <summary>Sideways swing of the waves, as a fraction of the width.</summary>
/// <minValue>0</minValue>
/// <maxValue>0.1</maxValue>
/// <defaultValue>0.02</defaultValue>
float Amplitude : register(c1);

/// <summary>Shift of the waves (animate it from 0 to 1 for a full cycle).</summary>
/// <minValue>0</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0</defaultValue>
float Phase : register(c2);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    // sin() takes radians: one full wave is 2*pi. Each row of the picture gets its own
    // sideways offset, so vertical lines become wavy.
    float offset = sin((uv.y * Frequency + Phase) * 6.2831853) * Amplitude;
    return tex2D(input, uv + float2(offset, 0));
}
