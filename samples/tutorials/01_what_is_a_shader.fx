/// <class>Lesson01PassThroughEffect</class>
/// <description>Lesson 1: what a pixel shader is. This one hands every pixel back unchanged.</description>
// Identity: true

// ---------------------------------------------------------------------------------------------
// Lesson 1 - What is a shader?
// ---------------------------------------------------------------------------------------------
// A pixel shader is a small function that the graphics card runs once for every pixel of an
// element, all of them at (nearly) the same time. It gets told *where* the pixel is and must
// answer with *what colour* it should be. That is all: no loops over the image, no access to
// neighbouring results, no memory that survives from one pixel to the next. Each call is
// independent, which is exactly why thousands of them can run in parallel.
//
// In WPF (and Silverlight) the element being drawn - an image, a button, a whole panel - is
// first rendered into a texture. The shader then reads from that texture and writes the
// final pixels. So an effect is really "a function from the picture to a new picture,
// computed one output pixel at a time".
//
// The language is HLSL (High Level Shading Language), a small C-like language with vector
// types built in. This file is a complete effect; every later lesson adds one idea to it.
// ---------------------------------------------------------------------------------------------

// The element's rendered picture arrives through a *sampler*: an object that can be asked for
// the colour at any position. `register(s0)` says which hardware slot it occupies; WPF always
// puts the element itself in s0 (it appears as the `Input` property of the effect class).
sampler2D input : register(s0);

// The entry point. Its name, `main`, is what the compiler is told to start from.
//   - `uv` is the pixel's position, handed in through the TEXCOORD semantic (a "semantic" is
//     the `: NAME` after a parameter; it tells the hardware what the value means).
//   - The `: COLOR` after the parentheses says the return value is the pixel's colour.
//   - float2 is a pair of floats, float4 a group of four: here red, green, blue and alpha.
float4 main(float2 uv : TEXCOORD) : COLOR
{
    // tex2D asks the sampler for the colour at uv. Returning it unchanged gives back the
    // original picture: the "hello world" of pixel shaders. Try `return 1 - tex2D(input, uv);`
    // and see what happens (then read lesson 6 to learn why that is not quite right).
    return tex2D(input, uv);
}
