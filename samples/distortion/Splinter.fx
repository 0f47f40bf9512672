// Profile: ps_3_0
/// <class>SplinterEffect</class>
/// <description>Shatters the picture into wedge-shaped shards around a point; each shard is pushed out and turned by its own random amount.</description>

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

float4 main(float2 uv : TEXCOORD) : COLOR
{
    float2 d = (uv - Center) * float2(AspectRatio, 1.0);
    // Which wedge: the angle in turns, cut into Shards equal pieces.
    float turns = atan2(d.y, d.x) / 6.2831853 + 0.5;
    float shard = floor(turns * Shards);
    // Two pseudo-random numbers per shard from one scrambled sine.
    float h = frac(sin(shard * 91.345 + 7.13) * 47453.5453);
    float h2 = frac(h * 17.17);
    // Push the shard outwards from the centre and turn it a little.
    float push = Spread * (0.3 + h);
    float2 dir = d / max(length(d), 0.0001);
    float s;
    float c;
    sincos((h2 - 0.5) * Spread * 4.0, s, c);
    float2 src = float2(d.x * c - d.y * s, d.x * s + d.y * c) - dir * push;
    return tex2D(input, Center + src / float2(AspectRatio, 1.0));
}
