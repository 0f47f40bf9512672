/// <class>Lesson04BrightnessEffect</class>
/// <description>Lesson 4: parameters and Shazzam tags. A Brightness parameter, exposed as a dependency property, brightens or darkens the input.</description>

// ---------------------------------------------------------------------------------------------
// Lesson 4 - Parameters, registers and Shazzam tags
// ---------------------------------------------------------------------------------------------
// A shader that always does the same thing is dull. A *global variable* declared outside any
// function is an input that stays constant for the whole picture: the application sets it
// before drawing. Each one lives in a *constant register*, c0, c1, ... (ps_2_0 has 32 of them
// in WPF); `register(c0)` pins it to one. In the generated WPF class every such global becomes
// a dependency property: set it from XAML, bind it, animate it.
//
// Lines starting with three slashes are Shazzam tags. The HLSL compiler sees ordinary comments;
// Shazzam reads them to build the effect class and the Tryout panel:
//     <class>        the name of the generated class        (class level, anywhere in the file)
//     <description>  a description for the generated class  (class level)
//     <summary>      the tooltip / XML doc of the parameter below
//     <minValue>, <maxValue>  the slider's range
//     <defaultValue> the property's default (and where the slider starts)
// A float parameter becomes a Double property; float2 a Point, float4 a Color (lesson 11).
// ---------------------------------------------------------------------------------------------

/// <summary>Added to every channel: below 0 darkens, above 0 brightens.</summary>
/// <minValue>-1</minValue>
/// <maxValue>1</maxValue>
/// <defaultValue>0.2</defaultValue>
float Brightness : register(c0);

/// <summary>Multiplies the distance of every channel from mid grey.</summary>
/// <minValue>0</minValue>
/// <maxValue>3</maxValue>
/// <defaultValue>1.2</defaultValue>
float Contrast : register(c1);

sampler2D input : register(s0);

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 c = tex2D(input, uv);

    // Because the colour is premultiplied, "mid grey" and "add Brightness" must be scaled by
    // alpha too: otherwise transparent pixels would light up. (Lesson 6 explains why.)
    c.rgb = (c.rgb - 0.5 * c.a) * Contrast + (0.5 + Brightness) * c.a;

    // saturate(x) clamps to 0..1. A premultiplied channel may never exceed alpha, so clamp to
    // that instead: min(x, alpha) after max(x, 0).
    c.rgb = min(max(c.rgb, 0), c.a);
    return c;
}
