/// <class>SplinterEffect</class>
/// <description>Shatters the picture into wedge-shaped shards around a point; each shard is pushed out and turned by its own random amount.</description>
/// <profile>ps_3_0</profile>

/// <summary>Point the cracks radiate from.</summary>
/// <minValue>0,0</minValue>
/// <maxValue>1,1</maxValue>
/// <defaultValue>0.5,0.5</defaultValue>
float2 Center : register(c0);

/// <summary>Number of shards around the point.</summary>
/// <minValue>3</minValue>
/// <maxValue>60</maxValue>
/// <defaultValue>14</defaultValue>
float Shards : register(c1);

/// <summary>How far the shards are displaced (0 leaves the picture whole).</summary>
/// <minValue>0</minValue>
/// <maxValue>0.2</maxValue>
/// <defaultValue>0.04</defaultValue>
float Spread : register(c2);

/// <summary>Width / height of the element, so the shards are not stretched.</summary>
/// <minValue>0.25</minValue>
/// <maxValue>4</maxValue>
/// <defaultValue>1.3333</defaultValue>
float AspectRatio : register(c3);

sampler2D input : register(s0);

// Pseudo-random numbers from whole numbers. Every value on the way is a whole number below 2^21,
// which float32 holds exactly, so every GPU computes the same pattern (a sine hash would
// magnify the last bits of sin, which differ from GPU to GPU).
// x mod 1021 for whole x, negative too (up to a million either way); the half step keeps
// floor clear of rounding.
float2 mod1021(float2 x) { return x - floor(x * (1.0 / 1021.0) + (0.5 / 1021.0)) * 1021.0; }
// (77 x^2 + x) mod 1021 for whole x from 0 to 1500: scrambles neighbouring values apart.
float2 scramble(float2 x) { return mod1021(mod1021(x * 77.0) * x + x); }
// Two independent values in [0, 1) per whole-numbered cell: the second lane starts from a salted x.
float2 hash2(float2 cell)
{
    return scramble(mod1021(scramble(mod1021(cell.x) + float2(0.0, 101.0)) + cell.y)) * (1.0 / 1021.0);
}

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Which wedge: the angle in turns, cut into Shards equal pieces.
    float turns = atan2(d.y, d.x) / 6.2831853 + 0.5;
    float shard = floor(turns * Shards);
    // Two pseudo-random numbers per shard.
    float2 random = hash2(float2(shard, 7.0));
    float h = random.x;
    float h2 = random.y;
    // Push the shard outwards from the centre and turn it a little.
    float push = Spread * (0.3 + h);
    float2 dir = d / max(length(d), 0.0001);
    float s;
    float c;
    sincos((h2 - 0.5) * Spread * 4.0, s, c);
    float2 src = float2(d.x * c - d.y * s, d.x * s + d.y * c) - dir * push;
    return tex2D(input, Center + src / float2(AspectRatio, 1.0));
}
