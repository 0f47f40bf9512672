"""The list-building walks give what the generator walks give, in the same order."""

from shazzam.compiler.driver import compile_hlsl
from shazzam.compiler.ir_walk import node_list, nodes, written_variables

SOURCE = """
struct S { float v; };
float f(S s, out float w) { w = s.v; return s.v * 2; }
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float x = uv.x + 1 + 2 * uv.y;
    float k = 0;
    S s; s.v = x;
    float w;
    while (k < 3) { x += f(s, w) - (k > 1 ? w : -x); k += 1; }
    float4 c = float4(x, uv, 1);
    c.rg = uv * 0.5;
    return c;
}
"""


def test_node_list_holds_every_node_of_nodes_in_the_same_order():
    c = compile_hlsl(SOURCE)
    assert c.ok, c.diagnostics
    for fn in c.module.functions:
        assert node_list(fn.body) == list(nodes(fn.body))


def test_written_variables_of_an_operator_of_leaves_or_a_literal_declaration_is_empty_and_else_the_targets():
    c = compile_hlsl(SOURCE)
    body = c.module.entry.body.body
    k_decl, loop = body[1], body[5]
    assert written_variables(k_decl) == set()
    assert written_variables(loop.condition) == set()
    written = written_variables(loop)
    names = {v.name for v in (s.var for s in body if hasattr(s, "var")) if id(v) in written}
    assert names == {"x", "k", "w"}
