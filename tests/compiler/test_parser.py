"""The HLSL parser: every construct, node spans, fxc-style errors, recovery and truncation."""

from __future__ import annotations

import random

import pytest
from shazzam.compiler.diagnostics import Diagnostics
from shazzam.compiler.front import ast
from shazzam.compiler.front.lexer import tokenize
from shazzam.compiler.front.parser import BUILTIN_TYPES, parse
from shazzam.compiler.front.preprocess import preprocess
from shazzam.compiler.front.tokens import Token, TokenKind
from shazzam.compiler.source import SourceFile


# --------------------------------------------------------------------------- helpers
def lex(text: str, name: str = "t.fx") -> tuple[list[Token], SourceFile]:
    """What the preprocessor would hand over for a file without directives: no NEWLINE tokens."""
    source = SourceFile(name, text)
    tokens = [t for t in tokenize(source, Diagnostics()) if t.kind is not TokenKind.NEWLINE]
    return tokens, source


def parse_text(text: str) -> tuple[ast.TranslationUnit, Diagnostics]:
    diags = Diagnostics()
    return parse(lex(text)[0], diags), diags


def parse_ok(text: str) -> ast.TranslationUnit:
    unit, diags = parse_text(text)
    assert [d.format() for d in diags] == []
    return unit


def body_of(text: str) -> list[ast.Stmt]:
    """The statements of `void f() { text }`."""
    (fn,) = parse_ok("void f() {\n" + text + "\n}").items
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    return fn.body.body


def expr_of(text: str) -> ast.Expr:
    (stmt,) = body_of(text + ";")
    assert isinstance(stmt, ast.ExprStmt)
    return stmt.expr


def sexpr(e: ast.Expr | ast.TypeName | None) -> str:
    """A compact, fully parenthesised rendering of an expression tree, to compare shapes."""
    match e:
        case None:
            return "_"
        case ast.IntLiteral(value=v, suffix=s) | ast.FloatLiteral(value=v, suffix=s):
            return f"{v}{s}"
        case ast.BoolLiteral(value=v):
            return str(v).lower()
        case ast.Name(name=n):
            return n
        case ast.TypeName(name=n, args=args):
            return n + (f"<{','.join(sexpr(a) for a in args)}>" if args else "")
        case ast.Unary(op=op, operand=x, postfix=True):
            return f"({sexpr(x)}{op})"
        case ast.Unary(op=op, operand=x):
            return f"({op}{sexpr(x)})"
        case ast.Binary(op=op, left=a, right=b):
            return f"({sexpr(a)} {op} {sexpr(b)})"
        case ast.Assign(op=op, target=a, value=b):
            return f"({sexpr(a)} {op} {sexpr(b)})"
        case ast.Conditional(condition=c, if_true=a, if_false=b):
            return f"({sexpr(c)} ? {sexpr(a)} : {sexpr(b)})"
        case ast.Comma(exprs=xs):
            return "(" + ", ".join(sexpr(x) for x in xs) + ")"
        case ast.Call(callee=f, args=xs):
            return f"{f}(" + ", ".join(sexpr(x) for x in xs) + ")"
        case ast.Construct(type=t, args=xs):
            return f"new {sexpr(t)}(" + ", ".join(sexpr(x) for x in xs) + ")"
        case ast.Cast(type=t, array_dims=dims, operand=x):
            return f"(cast {sexpr(t)}{''.join(f'[{sexpr(d)}]' for d in dims)} {sexpr(x)})"
        case ast.Member(base=b, name=n):
            return f"{sexpr(b)}.{n}"
        case ast.Index(base=b, index=i):
            return f"{sexpr(b)}[{sexpr(i)}]"
        case ast.InitList(items=xs):
            return "{" + ", ".join(sexpr(x) for x in xs) + "}"
    raise AssertionError(f"unexpected node {e!r}")


def messages(diags: Diagnostics) -> list[str]:
    return [f"{d.span.line}:{d.span.column}: {d.code}: {d.message}" for d in diags]


# --------------------------------------------------------------------------- type names
def test_builtin_types_include_vector_and_matrix_suffixes_of_every_scalar() -> None:
    for name in ("float", "float4", "float4x4", "half2x3", "min16float3", "dword", "int1x1", "bool4",
                 "double2", "uint3", "min12int2", "vector", "matrix", "sampler2D", "samplerCUBE",
                 "sampler_state", "SamplerState", "texture", "Texture", "textureCUBE", "string", "void"):
        assert name in BUILTIN_TYPES
    for name in ("float5", "float4x5", "void4", "string2", "sampler2D4"):
        assert name not in BUILTIN_TYPES


def test_vector_and_matrix_templates_keep_their_arguments() -> None:
    (v, m) = parse_ok("vector<float, 3> v; matrix<half, 2, 3> m;").items
    assert isinstance(v, ast.VarDecl) and isinstance(m, ast.VarDecl)
    assert sexpr(v.type) == "vector<float,3>"
    assert sexpr(m.type) == "matrix<half,2,3>"
    assert v.type.span.text == "vector<float, 3>"


def test_d3d10_texture_templates_parse_as_types() -> None:
    (t,) = parse_ok("Texture2D<float4> tex : register(t0);").items
    assert isinstance(t, ast.VarDecl) and sexpr(t.type) == "Texture2D<float4>"


def test_template_arguments_accept_constant_arithmetic_without_reading_greater_than() -> None:
    (v,) = parse_ok("vector<float, 1 + 2> v;").items
    assert isinstance(v, ast.VarDecl)
    assert sexpr(v.type) == "vector<float,(1 + 2)>"


# --------------------------------------------------------------------------- globals
def test_global_with_qualifiers_several_declarators_arrays_and_initializers() -> None:
    (decl,) = parse_ok("static const float a = 1, b[3] = {1, 2, 3}, c[] = {4, {5, 6}};").items
    assert isinstance(decl, ast.VarDecl)
    assert decl.qualifiers == ["static", "const"]
    assert decl.type.name == "float"
    a, b, c = decl.declarators
    assert (a.name, a.array_dims, sexpr(a.initializer)) == ("a", [], "1")
    assert [sexpr(d) for d in b.array_dims] == ["3"] and sexpr(b.initializer) == "{1, 2, 3}"
    assert c.array_dims == [None] and sexpr(c.initializer) == "{4, {5, 6}}"
    assert c.span.text == "c[] = {4, {5, 6}}"
    assert decl.span.text.endswith(";")


@pytest.mark.parametrize(
    "qualifier", ["static", "const", "uniform", "extern", "volatile", "shared", "row_major", "column_major", "precise"]
)
def test_every_global_qualifier_is_kept(qualifier: str) -> None:
    (decl,) = parse_ok(f"{qualifier} float4x4 m;").items
    assert isinstance(decl, ast.VarDecl) and decl.qualifiers == [qualifier]


def test_semantics_and_both_register_forms() -> None:
    unit = parse_ok(
        "sampler2D input : register(s0);\n"
        "sampler2D tex : register(ps_2_0, s1);\n"
        "float4 pos : TEXCOORD0;\n"
    )
    regs = [d.declarators[0].register for d in unit.items if isinstance(d, ast.VarDecl)]
    assert regs[0] is not None and (regs[0].profile, regs[0].register) == (None, "s0")
    assert regs[0].span.text == "register(s0)"
    assert regs[1] is not None and (regs[1].profile, regs[1].register) == ("ps_2_0", "s1")
    pos = unit.items[2]
    assert isinstance(pos, ast.VarDecl)
    d = pos.declarators[0]
    assert (d.semantic, d.register) == ("TEXCOORD0", None)
    assert d.semantic_span is not None and d.semantic_span.text == "TEXCOORD0"


def test_annotations_are_parsed_and_dropped() -> None:
    (decl,) = parse_ok(
        'float amount : register(c0) < string UIName = "Amount"; float UIMin = 0; float UIMax = -1.5;'
        " int a = 1, b = 2; float2 r = {0, 1}; > = 0.5;"
    ).items
    assert isinstance(decl, ast.VarDecl)
    d = decl.declarators[0]
    assert d.register is not None and d.register.register == "c0"
    assert sexpr(d.initializer) == "0.5"


def test_empty_annotation_directly_followed_by_initializer() -> None:
    body = body_of("float v <>= 0;")
    (stmt,) = body
    assert isinstance(stmt, ast.DeclStmt) and isinstance(stmt.decl, ast.VarDecl)
    assert sexpr(stmt.decl.declarators[0].initializer) == "0"


def test_splitting_an_annotations_closing_token_leaves_the_callers_tokens_alone() -> None:
    tokens, _ = lex("float v <>= 0;")
    before = list(tokens)
    diags = Diagnostics()
    parse(tokens, diags)
    assert [d.format() for d in diags] == []
    assert tokens == before and [t.text for t in tokens].count(">=") == 1


def test_sampler_state_initializer_becomes_state_block() -> None:
    (tex, samp) = parse_ok(
        "texture tx;\nsampler2D s = sampler_state { Texture = <tx>; AddressU = Clamp; MipFilter = LINEAR; };"
    ).items
    assert isinstance(samp, ast.VarDecl)
    block = samp.declarators[0].initializer
    assert isinstance(block, ast.StateBlock)
    assert [(n, v) for n, v, _ in block.entries] == [("Texture", "<tx>"), ("AddressU", "Clamp"), ("MipFilter", "LINEAR")]
    assert block.entries[0][2].text == "Texture = <tx>"
    assert block.span.text.startswith("sampler_state {") and block.span.text.endswith("}")


def test_d3d10_style_sampler_state_without_equals() -> None:
    (samp,) = parse_ok("SamplerState s { Filter = MIN_MAG_MIP_LINEAR; };").items
    assert isinstance(samp, ast.VarDecl)
    block = samp.declarators[0].initializer
    assert isinstance(block, ast.StateBlock) and block.entries[0][:2] == ("Filter", "MIN_MAG_MIP_LINEAR")


def test_string_globals_parse_with_their_text_dropped() -> None:
    (decl,) = parse_ok('string Description = "a" "b";').items
    assert isinstance(decl, ast.VarDecl) and decl.declarators[0].initializer is None


# --------------------------------------------------------------------------- struct, typedef
def test_struct_fields_with_semantics_and_interpolation_modifiers() -> None:
    (s,) = parse_ok(
        "struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; linear centroid float a, b[2]; };"
    ).items
    assert isinstance(s, ast.StructDecl) and s.name == "VSOut" and s.variables is None
    assert [(f.name, f.type.name, f.semantic) for f in s.fields] == [
        ("pos", "float4", "POSITION"), ("uv", "float2", "TEXCOORD0"), ("a", "float", None), ("b", "float", None),
    ]
    assert s.fields[2].qualifiers == ["linear", "centroid"]
    assert [sexpr(d) for d in s.fields[3].array_dims] == ["2"]
    assert s.fields[0].span.text == "float4 pos : POSITION"
    assert s.span.text.startswith("struct VSOut") and s.span.text.endswith("};")


def test_struct_followed_by_declarators_and_then_usable_as_type() -> None:
    (s, use) = parse_ok("struct P { float x; } p1, p2 = {1};\nP p3 = (P)0;").items
    assert isinstance(s, ast.StructDecl) and s.variables is not None
    assert [d.name for d in s.variables.declarators] == ["p1", "p2"]
    assert s.variables.type.name == "P"
    assert isinstance(use, ast.VarDecl) and use.type.name == "P"
    assert sexpr(use.declarators[0].initializer) == "(cast P 0)"


def test_anonymous_struct_with_variables() -> None:
    (s,) = parse_ok("static struct { float a; } g;").items
    assert isinstance(s, ast.StructDecl) and s.name is None
    assert s.variables is not None and s.variables.qualifiers == ["static"]
    assert s.variables.declarators[0].name == "g"


def test_typedefs_declare_type_names() -> None:
    unit = parse_ok(
        "typedef float4 color_t, pair_t[2];\ntypedef const struct { float v; } Box;\n"
        "color_t c = color_t(1, 2, 3, 4);\nBox b;"
    )
    t1, t2, c, b = unit.items
    assert isinstance(t1, ast.TypedefDecl) and isinstance(t1.type, ast.TypeName)
    assert [(n, [sexpr(d) for d in dims]) for n, dims, _ in t1.names] == [("color_t", []), ("pair_t", ["2"])]
    assert isinstance(t2, ast.TypedefDecl) and t2.qualifiers == ["const"] and isinstance(t2.type, ast.StructDecl)
    assert isinstance(c, ast.VarDecl) and sexpr(c.declarators[0].initializer) == "new color_t(1, 2, 3, 4)"
    assert isinstance(b, ast.VarDecl) and b.type.name == "Box"


def test_local_struct_and_typedef() -> None:
    stmts = body_of("struct L { float a; }; typedef L M; M m; m.a = 1;")
    assert [type(s).__name__ for s in stmts] == ["DeclStmt", "DeclStmt", "DeclStmt", "ExprStmt"]


# --------------------------------------------------------------------------- functions
def test_function_with_attributes_modifiers_params_and_return_semantic() -> None:
    (fn,) = parse_ok(
        "[numthreads(8, 8, 1)] inline float4 main(float2 uv : TEXCOORD0, in out float x, inout float y,\n"
        "    out float4 o : COLOR1, uniform float k = 2, const float arr[2], nointerpolation float n) : COLOR\n"
        "{ return 0; }"
    ).items
    assert isinstance(fn, ast.FunctionDecl)
    assert [(a.name, [sexpr(x) for x in a.args]) for a in fn.attributes] == [("numthreads", ["8", "8", "1"])]
    assert fn.modifiers == ["inline"]
    assert (fn.return_type.name, fn.name, fn.return_semantic) == ("float4", "main", "COLOR")
    assert fn.name_span.text == "main"
    assert fn.return_semantic_span is not None and fn.return_semantic_span.text == "COLOR"
    p = fn.params
    assert [(x.modifiers, x.type.name, x.name, x.semantic) for x in p] == [
        ([], "float2", "uv", "TEXCOORD0"),
        (["in", "out"], "float", "x", None),
        (["inout"], "float", "y", None),
        (["out"], "float4", "o", "COLOR1"),
        (["uniform"], "float", "k", None),
        (["const"], "float", "arr", None),
        (["nointerpolation"], "float", "n", None),
    ]
    assert sexpr(p[4].default) == "2"
    assert [sexpr(d) for d in p[5].array_dims] == ["2"]
    assert p[0].span.text == "float2 uv : TEXCOORD0"
    assert p[0].semantic_span is not None and p[0].semantic_span.text == "TEXCOORD0"
    assert fn.body is not None and fn.span.text.startswith("[numthreads") and fn.span.text.endswith("}")


def test_forward_declaration_void_parameters_and_unnamed_parameters() -> None:
    unit = parse_ok("float f(float, float);\nstatic precise float g(void);\nfloat g(void) { return 1; }")
    f, g1, g2 = unit.items
    assert isinstance(f, ast.FunctionDecl) and f.body is None and [p.name for p in f.params] == ["", ""]
    assert isinstance(g1, ast.FunctionDecl) and g1.params == [] and g1.modifiers == ["static", "precise"]
    assert isinstance(g2, ast.FunctionDecl) and g2.body is not None


def test_technique_and_pass_blocks_are_ignored() -> None:
    unit = parse_ok(
        "float4 main() : COLOR { return 0; }\n"
        "technique T < string x = \"y\"; > { pass P0 { PixelShader = compile ps_2_0 main(); } }\n"
        "technique10 { pass { } };\ntechnique11 U { }\nfloat after;"
    )
    assert [type(i).__name__ for i in unit.items] == ["FunctionDecl", "VarDecl"]


def test_technique_keyword_is_case_insensitive_as_in_fxc() -> None:
    unit = parse_ok("Technique T { pass { } }\nTECHNIQUE { }\nfloat a;")
    assert [type(i).__name__ for i in unit.items] == ["VarDecl"]


def test_stray_semicolons_at_top_level_are_allowed() -> None:
    assert len(parse_ok(";; float a;;").items) == 1


# --------------------------------------------------------------------------- statements
def test_local_declarations_and_expression_statements() -> None:
    stmts = body_of("float4 c = 0, d; const float k = 1; c = d; float4(1, 2, 3, 4); float sample = 2;")
    kinds = [type(s).__name__ for s in stmts]
    assert kinds == ["DeclStmt", "DeclStmt", "ExprStmt", "ExprStmt", "DeclStmt"]
    first = stmts[0]
    assert isinstance(first, ast.DeclStmt) and isinstance(first.decl, ast.VarDecl)
    assert [d.name for d in first.decl.declarators] == ["c", "d"]
    assert first.span.text == "float4 c = 0, d;"
    assert isinstance(stmts[3], ast.ExprStmt) and sexpr(stmts[3].expr) == "new float4(1, 2, 3, 4)"


def test_interpolation_words_are_still_plain_names() -> None:
    assert sexpr(expr_of("linear = sample + centroid")) == "(linear = (sample + centroid))"


def test_if_else_chain() -> None:
    (stmt,) = body_of("if (a) b = 1; else if (c) ; else { return; }")
    assert isinstance(stmt, ast.If) and sexpr(stmt.condition) == "a"
    assert isinstance(stmt.then, ast.ExprStmt)
    inner = stmt.otherwise
    assert isinstance(inner, ast.If) and isinstance(inner.then, ast.Empty)
    assert isinstance(inner.otherwise, ast.Block) and isinstance(inner.otherwise.body[0], ast.Return)
    assert stmt.span.text == "if (a) b = 1; else if (c) ; else { return; }"


def test_dangling_else_binds_to_nearest_if() -> None:
    (stmt,) = body_of("if (a) if (b) x = 1; else x = 2;")
    assert isinstance(stmt, ast.If) and stmt.otherwise is None
    assert isinstance(stmt.then, ast.If) and stmt.then.otherwise is not None


def test_for_with_declaration_expression_or_empty_parts() -> None:
    s1, s2, s3 = body_of(
        "for (int i = 0, j = 1; i < 3; i++, j += 2) x += i;\nfor (i = 0; ; ) break;\nfor (;;) { continue; }"
    )
    assert isinstance(s1, ast.For) and isinstance(s1.init, ast.DeclStmt)
    assert sexpr(s1.condition) == "(i < 3)" and sexpr(s1.step) == "((i++), (j += 2))"
    assert isinstance(s2, ast.For) and isinstance(s2.init, ast.ExprStmt) and s2.condition is None and s2.step is None
    assert isinstance(s2.body, ast.Break)
    assert isinstance(s3, ast.For) and s3.init is None and isinstance(s3.body, ast.Block)


def test_while_and_do_while() -> None:
    w, d = body_of("while (x < 3) x++;\ndo { x--; } while (x > 0);")
    assert isinstance(w, ast.While) and sexpr(w.condition) == "(x < 3)"
    assert isinstance(d, ast.DoWhile) and sexpr(d.condition) == "(x > 0)" and isinstance(d.body, ast.Block)
    assert d.span.text == "do { x--; } while (x > 0);"


def test_switch_groups_consecutive_labels_into_one_case() -> None:
    (sw,) = body_of("switch (i) { case 0: case 1 + 1: x = 1; break; default: discard; case 3: {} }")
    assert isinstance(sw, ast.Switch) and sexpr(sw.selector) == "i"
    assert [[sexpr(label) for label in c.labels] for c in sw.cases] == [["0", "(1 + 1)"], ["_"], ["3"]]
    assert [type(s).__name__ for s in sw.cases[0].body] == ["ExprStmt", "Break"]
    assert isinstance(sw.cases[1].body[0], ast.Discard)
    assert sw.cases[0].span.text == "case 0: case 1 + 1: x = 1; break;"


def test_jump_statements() -> None:
    stmts = body_of("return; return a + 1; discard; ;")
    assert [type(s).__name__ for s in stmts] == ["Return", "Return", "Discard", "Empty"]
    assert isinstance(stmts[0], ast.Return) and stmts[0].value is None
    assert isinstance(stmts[1], ast.Return) and sexpr(stmts[1].value) == "(a + 1)"


@pytest.mark.parametrize("attr", ["unroll", "loop", "branch", "flatten", "fastopt", "forcecase", "call"])
def test_statement_attributes(attr: str) -> None:
    stmt = {"branch": "if (a) x = 1;", "flatten": "if (a) x = 1;", "forcecase": "switch (a) { default: break; }",
            "call": "switch (a) { default: break; }"}.get(attr, "for (;;) break;")
    (s,) = body_of(f"[{attr}] {stmt}")
    assert isinstance(s, ast.If | ast.For | ast.Switch)
    assert [a.name for a in s.attributes] == [attr]
    assert s.attributes[0].span.text == f"[{attr}]"


def test_attribute_arguments_and_several_attributes_on_loops() -> None:
    w, d = body_of("[unroll(8)][fastopt] while (a) a--;\n[loop] do a++; while (a < 2);")
    assert isinstance(w, ast.While) and [(a.name, [sexpr(x) for x in a.args]) for a in w.attributes] == [
        ("unroll", ["8"]), ("fastopt", []),
    ]
    assert isinstance(d, ast.DoWhile) and [a.name for a in d.attributes] == ["loop"]


# --------------------------------------------------------------------------- expressions
@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("a + b * c", "(a + (b * c))"),
        ("a - b - c", "((a - b) - c)"),
        ("a * b / c % d", "(((a * b) / c) % d)"),
        ("a << 1 + 2", "(a << (1 + 2))"),
        ("a < b == c > d", "((a < b) == (c > d))"),
        ("a <= b != c >= d", "((a <= b) != (c >= d))"),
        ("a & b ^ c | d", "(((a & b) ^ c) | d)"),
        ("a || b && c | d", "(a || (b && (c | d)))"),
        ("a >> b << c", "((a >> b) << c)"),
        ("a = b = c", "(a = (b = c))"),
        ("a += b -= c", "(a += (b -= c))"),
        ("a ? b : c ? d : e", "(a ? b : (c ? d : e))"),
        ("a || b ? c + 1 : d", "((a || b) ? (c + 1) : d)"),
        ("a = b ? c : d", "(a = (b ? c : d))"),
        ("a, b = c, d", "(a, (b = c), d)"),
        ("-a * !b", "((-a) * (!b))"),
        ("~-+a", "(~(-(+a)))"),
        ("++a + b--", "((++a) + (b--))"),
        ("-a.x[2]++", "(-(a.x[2]++))"),
        ("(a + b) * c", "((a + b) * c)"),
        ("f(a, b + 1)", "f(a, (b + 1))"),
        ("g()", "g()"),
        ("float4(a, 1).xyz", "new float4(a, 1).xyz"),
        ("m._m00_m11", "m._m00_m11"),
        ("a[i][j + 1]", "a[i][(j + 1)]"),
        ("(float3)x + y", "((cast float3 x) + y)"),
        ("(float3)(float)x", "(cast float3 (cast float x))"),
        ("(float[2])x", "(cast float[2] x)"),
        ("(float4(1, 2, 3, 4))", "new float4(1, 2, 3, 4)"),
        ("(x)", "x"),
        ("-(float)x", "(-(cast float x))"),
        ("(vector<float, 2>)x", "(cast vector<float,2> x)"),
        ("vector<float, 2>(1, 2)", "new vector<float,2>(1, 2)"),
        ("true && false", "(true && false)"),
        ("1.5f + 2h + 3u + 0x10 + .5", "((((1.5f + 2.0h) + 3u) + 16) + 0.5)"),
    ],
)
def test_expression_shapes(text: str, tree: str) -> None:
    assert sexpr(expr_of(text)) == tree


@pytest.mark.parametrize("op", ["=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="])
def test_every_assignment_operator(op: str) -> None:
    e = expr_of(f"a {op} b")
    assert isinstance(e, ast.Assign) and e.op == op


def test_literal_nodes_carry_values_and_suffixes() -> None:
    e = expr_of("f(1, 2u, 1.5, 2.0h, true, false)")
    assert isinstance(e, ast.Call) and e.callee == "f" and e.callee_span.text == "f"
    a = e.args
    assert isinstance(a[0], ast.IntLiteral) and (a[0].value, a[0].suffix) == (1, "")
    assert isinstance(a[1], ast.IntLiteral) and (a[1].value, a[1].suffix) == (2, "u")
    assert isinstance(a[2], ast.FloatLiteral) and (a[2].value, a[2].suffix) == (1.5, "")
    assert isinstance(a[3], ast.FloatLiteral) and a[3].suffix == "h"
    assert isinstance(a[4], ast.BoolLiteral) and a[4].value is True
    assert isinstance(a[5], ast.BoolLiteral) and a[5].value is False


def test_struct_names_turn_parentheses_into_casts_but_variables_do_not() -> None:
    unit = parse_ok("struct S { float a; };\nvoid f() { float v; float k = (S)v; float j = (v) - 1; }")
    fn = unit.items[1]
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    _, k, j = fn.body.body
    assert isinstance(k, ast.DeclStmt) and isinstance(k.decl, ast.VarDecl)
    assert sexpr(k.decl.declarators[0].initializer) == "(cast S v)"
    assert isinstance(j, ast.DeclStmt) and isinstance(j.decl, ast.VarDecl)
    assert sexpr(j.decl.declarators[0].initializer) == "(v - 1)"


def test_init_lists_only_where_an_initializer_is_allowed() -> None:
    _, diags = parse_text("void f() { x = {1, 2}; }")
    assert messages(diags) == ["1:16: X3000: syntax error: unexpected token '{'"]


# --------------------------------------------------------------------------- spans
def test_expression_spans_cover_exactly_their_source() -> None:
    e = expr_of("a.rgb * (float3)f(b[1], 2) + -c++")
    assert e.span.text == "a.rgb * (float3)f(b[1], 2) + -c++"
    assert isinstance(e, ast.Binary)
    left = e.left
    assert isinstance(left, ast.Binary) and left.left.span.text == "a.rgb"
    assert isinstance(left.left, ast.Member) and left.left.name_span.text == "rgb"
    cast = left.right
    assert isinstance(cast, ast.Cast) and cast.span.text == "(float3)f(b[1], 2)"
    assert cast.type.span.text == "float3"
    call = cast.operand
    assert isinstance(call, ast.Call) and call.args[0].span.text == "b[1]"
    assert e.right.span.text == "-c++"


def test_parenthesised_expression_span_includes_the_parentheses() -> None:
    e = expr_of("(a + b) * c")
    assert isinstance(e, ast.Binary) and e.left.span.text == "(a + b)" and e.span.text == "(a + b) * c"


def test_spans_mixing_macro_and_written_tokens_cover_the_use_site() -> None:
    source = SourceFile("m.fx", "#define ONE 1.0\n#define TWICE(x) (x * 2)\nfloat b;\nfloat a = b + ONE;\nfloat c = TWICE(b);\n")
    diags = Diagnostics()
    unit = parse(preprocess(source, diags), diags)
    assert len(diags) == 0
    _, a, c = unit.items
    assert isinstance(a, ast.VarDecl) and isinstance(c, ast.VarDecl)
    init = a.declarators[0].initializer
    assert init is not None and init.span.text == "b + ONE" and init.span.line == 4
    whole = c.declarators[0].initializer  # all of it out of the macro body: the body text, and where used
    assert isinstance(whole, ast.Binary) and whole.span.text == "(x * 2)"
    assert whole.span.expanded_from is not None and whole.span.expanded_from.line == 5


def test_node_positions_are_line_and_column_of_the_source() -> None:
    (_, fn) = parse_ok("float g;\nfloat4 main() : COLOR\n{\n    return  g * 2;\n}\n").items
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    ret = fn.body.body[0]
    assert isinstance(ret, ast.Return) and ret.value is not None
    assert (ret.span.line, ret.span.column) == (4, 5)
    assert (ret.value.span.line, ret.value.span.column) == (4, 13)
    assert fn.body.span.text.startswith("{") and fn.body.span.text.endswith("}")
    assert (fn.span.line, fn.span.column) == (2, 1)


# --------------------------------------------------------------------------- errors
@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("float4 main() : COLOR { return 1 + ; }", "1:36: X3000: syntax error: unexpected token ';'"),
        ("float4 main() : COLOR { return (1; }", "1:34: X3000: syntax error: unexpected token ';'"),
        ("float a = 1.0 2.0;", "1:15: X3000: syntax error: unexpected float constant"),
        ("float a = 1 2;", "1:13: X3000: syntax error: unexpected integer constant"),
        ('float a = "x";', "1:11: X3000: syntax error: unexpected string constant"),
        ("floa4 a;", "1:1: X3000: unrecognized identifier 'floa4'"),
        ("void f() { floa4 a = 1; }", "1:12: X3000: unrecognized identifier 'floa4'"),
        ("void f() { else x; }", "1:12: X3000: syntax error: unexpected token 'else'"),
        ("void f() { case 1: ; }", "1:12: X3000: syntax error: unexpected token 'case'"),
        ("float if;", "1:7: X3000: syntax error: unexpected token 'if'"),
        ("float float4;", "1:7: X3000: syntax error: unexpected token 'float4'"),
        ("float4 main() : COLOR { return 0;", "1:34: X3000: syntax error: unexpected end of file"),
        ("}", "1:1: X3000: syntax error: unexpected token '}'"),
        ("void f() { a.1; }", "1:13: X3000: syntax error: unexpected float constant"),
    ],
)
def test_syntax_errors_are_fxc_style_with_exact_position(text: str, expected: str) -> None:
    _, diags = parse_text(text)
    assert messages(diags) == [expected]


def test_error_span_is_the_offending_token() -> None:
    _, diags = parse_text("float a = 1 + ;")
    (d,) = diags
    assert d.span is not None and d.span.text == ";" and d.format() == "t.fx(1,15): error X3000: syntax error: unexpected token ';'"


def test_several_independent_errors_are_reported_without_cascade() -> None:
    unit, diags = parse_text(
        "float4 main(float2 uv : TEXCOORD) : COLOR {\n"
        "    float4 c = tex2D(input, uv)\n"
        "    c.r = 1 +;\n"
        "    floa4 k = 2;\n"
        "    if (c.r > ) c = 0;\n"
        "    for (int i = 0; i < 3 x; i++) { c += 1; }\n"
        "    c = foo(1, 2;\n"
        "    c.g = 3;\n"
        "    return c;\n"
        "}\n"
        "float4 other() : COLOR { return 0 }\n"
        "float x = ;\n"
        "struct S { float a; }\n"
        "float y;\n"
    )
    assert messages(diags) == [
        "3:5: X3000: syntax error: unexpected token 'c'",
        "3:14: X3000: syntax error: unexpected token ';'",
        "4:5: X3000: unrecognized identifier 'floa4'",
        "5:15: X3000: syntax error: unexpected token ')'",
        "6:27: X3000: syntax error: unexpected token 'x'",
        "7:17: X3000: syntax error: unexpected token ';'",
        "11:35: X3000: syntax error: unexpected token '}'",
        "12:11: X3000: syntax error: unexpected token ';'",
        "14:1: X3000: syntax error: unexpected token 'float'",
    ]
    names = [getattr(i, "name", None) for i in unit.items]
    assert names[:3] == ["main", "other", "S"]
    main = unit.items[0]
    assert isinstance(main, ast.FunctionDecl) and main.body is not None
    assert [type(s).__name__ for s in main.body.body] == ["If", "ExprStmt", "Return"]
    last = unit.items[-1]
    assert isinstance(last, ast.VarDecl) and last.declarators[0].name == "y"


def test_broken_if_condition_still_parses_both_branches() -> None:
    unit, diags = parse_text("void f() {\n if (a > ) x = 1; else if (b) y = 2; else z = 3;\n w = 4;\n}")
    assert messages(diags) == ["2:10: X3000: syntax error: unexpected token ')'"]
    fn = unit.items[0]
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    stmt, w = fn.body.body
    assert isinstance(stmt, ast.If) and isinstance(stmt.otherwise, ast.If) and stmt.otherwise.otherwise is not None
    assert isinstance(w, ast.ExprStmt)


def test_error_in_a_branch_keeps_the_else() -> None:
    unit, diags = parse_text("void f() { if (a) x = ; else y = 2; while (b) z = ); w = 1; }")
    assert len(diags) == 2
    fn = unit.items[0]
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    assert [type(s).__name__ for s in fn.body.body] == ["If", "While", "ExprStmt"]
    first = fn.body.body[0]
    assert isinstance(first, ast.If) and isinstance(first.then, ast.Empty) and isinstance(first.otherwise, ast.ExprStmt)


def test_error_in_if_keyword_position_drops_its_else_too() -> None:
    _, diags = parse_text("void f() { if a) x = 1; else y = 2; }")
    assert messages(diags) == ["1:15: X3000: syntax error: unexpected token 'a'"]


def test_missing_closing_brace_ends_the_block_at_the_next_function() -> None:
    unit, diags = parse_text(
        "float4 f() : COLOR {\n    if (a) {\n        return 1;\n}\nfloat4 main() : COLOR { return 0; }\n"
        "technique T { pass { } }\n"
    )
    assert messages(diags) == ["5:1: X3000: syntax error: unexpected token 'float4'"]
    (d,) = diags
    assert d.notes[0][0] == "this '{' is never closed" and d.notes[0][1] is not None and d.notes[0][1].line == 1
    assert [getattr(i, "name", None) for i in unit.items] == ["f", "main"]


def test_missing_opening_brace_of_a_function_body() -> None:
    unit, diags = parse_text("float4 main() : COLOR\n    float4 c = 1;\n    return c;\n}\nfloat x;")
    assert messages(diags) == ["2:5: X3000: syntax error: unexpected token 'float4'"]
    main, x = unit.items
    assert isinstance(main, ast.FunctionDecl) and main.body is not None and len(main.body.body) == 2
    assert isinstance(x, ast.VarDecl)


def test_statements_left_outside_by_a_missing_opening_brace_are_one_error_more() -> None:
    unit, diags = parse_text(
        "void f() {\n    do\n        c = 1;\n    } while (c);\n    c.r = 2;\n    ++c;\n    return;\n}\nfloat g;"
    )
    assert messages(diags) == [
        "4:5: X3000: syntax error: unexpected token '}'",
        "4:7: X3000: syntax error: unexpected token 'while'",
    ]
    assert [type(i).__name__ for i in unit.items] == ["FunctionDecl", "VarDecl"]


def test_struct_missing_its_closing_brace_ends_at_the_next_file_level_line() -> None:
    unit, diags = parse_text("struct S {\n    float a;\n    float b;\ntypedef S T;\nT t;")
    assert messages(diags) == ["4:1: X3000: syntax error: unexpected token 'typedef'"]
    s, t, v = unit.items
    assert isinstance(s, ast.StructDecl) and [f.name for f in s.fields] == ["a", "b"]
    assert isinstance(t, ast.TypedefDecl) and isinstance(v, ast.VarDecl)


def test_statements_before_the_first_case_label_are_one_error() -> None:
    unit, diags = parse_text("void f() { switch (a) { x = 1; y = 2; case 1: break; } }")
    assert messages(diags) == ["1:25: X3000: syntax error: unexpected token 'x'"]
    fn = unit.items[0]
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    sw = fn.body.body[0]
    assert isinstance(sw, ast.Switch) and [len(c.body) for c in sw.cases] == [2, 1]


def test_struct_without_body_does_not_declare_a_type() -> None:
    _, diags = parse_text("void f() {\n    struct c.r = 1;\n    c.g = 2;\n}")
    assert messages(diags) == ["2:13: X3000: syntax error: unexpected token '.'"]


def test_missing_semicolon_before_a_new_line_resumes_on_that_line() -> None:
    unit, diags = parse_text("float a = 1\nfloat4 main() : COLOR { return a; }\n")
    assert messages(diags) == ["2:1: X3000: syntax error: unexpected token 'float4'"]
    assert [getattr(i, "name", None) for i in unit.items] == ["main"]


def test_error_inside_struct_field_keeps_the_fields_already_read() -> None:
    unit, diags = parse_text("struct S { float a; float b c; float e[; float d; };\nS s;")
    assert messages(diags) == [
        "1:29: X3000: syntax error: unexpected token 'c'",
        "1:40: X3000: syntax error: unexpected token ';'",
    ]
    s = unit.items[0]
    assert isinstance(s, ast.StructDecl) and [f.name for f in s.fields] == ["a", "b", "d"]
    assert isinstance(unit.items[1], ast.VarDecl)


def test_errors_inside_switch_recover_per_statement() -> None:
    unit, diags = parse_text("void f() { switch (a) { case 1: x = ; y = 1; default: z = ); } w = 1; }")
    assert len(diags) == 2
    fn = unit.items[0]
    assert isinstance(fn, ast.FunctionDecl) and fn.body is not None
    sw, w = fn.body.body
    assert isinstance(sw, ast.Switch) and [len(c.body) for c in sw.cases] == [1, 0]
    assert isinstance(w, ast.ExprStmt)


def test_stray_closing_brace_at_top_level_is_reported_once() -> None:
    unit, diags = parse_text("float a;\n}\nfloat b;")
    assert messages(diags) == ["2:1: X3000: syntax error: unexpected token '}'"]
    assert len(unit.items) == 2


def test_preprocessor_directive_reaching_the_parser_is_one_error_per_line() -> None:
    unit, diags = parse_text("#define X 1 + 2\nfloat a;\n#pragma warning(disable: 3571)\nfloat b;")
    assert messages(diags) == [
        "1:1: X3000: unexpected preprocessor directive",
        "3:1: X3000: unexpected preprocessor directive",
    ]
    assert len(unit.items) == 2


def test_raw_stream_with_newline_tokens_is_accepted() -> None:
    source = SourceFile("t.fx", "float a;\n#define X\nfloat b;\n")
    diags = Diagnostics()
    unit = parse(tokenize(source, diags), diags)
    assert len(unit.items) == 2 and len(diags) == 1


def test_empty_inputs() -> None:
    assert parse([], Diagnostics()).items == []
    assert parse_ok("").items == []
    assert parse_ok("  // only a comment\n").items == []


def test_stream_without_eof_token_still_parses() -> None:
    tokens, _ = lex("float a;")
    diags = Diagnostics()
    unit = parse(tokens[:-1], diags)
    assert len(unit.items) == 1 and len(diags) == 0


def test_deep_nesting_is_an_error_not_a_crash() -> None:
    deep_parens = "(" * 300 + "1" + ")" * 300
    deep_blocks = "{" * 300 + "}" * 300
    unit, diags = parse_text(
        f"float a = {deep_parens};\nvoid f() {deep_blocks}\nfloat b = {'-' * 2000}1;\nfloat c;"
    )
    # 2000 prefix operators are nesting too (the checker recurses through each): located, not SZ0002
    assert [(d.code, d.span.line) for d in diags] == [("SZ0100", 1), ("SZ0100", 2), ("SZ0100", 3)]
    assert isinstance(unit.items[-1], ast.VarDecl) and unit.items[-1].declarators[0].name == "c"


def test_deeply_nested_template_arguments_are_an_error_not_a_crash() -> None:
    _, diags = parse_text("vector<" * 500 + "float" + ">" * 500 + " v;\nfloat ok;")
    assert [d.code for d in diags] == ["SZ0100"]


def test_nesting_within_the_limit_parses() -> None:
    e = expr_of("(" * 40 + "x" + ")" * 40)
    assert sexpr(e) == "x"


# --------------------------------------------------------------------------- truncation
SHADER = """\
/// <class>Ripple</class>
sampler2D input : register(s0);
sampler2D tex2 : register(ps_2_0, s1) < string UIName = "x"; float UIMin = 0; >;
float4 color : register(c0);
float amp : register(c1) = 0.5, freq : register(c2);
static const float w[3] = { 0.2, 0.5, { 0.3 } };
texture tx;
sampler2D s3 = sampler_state { Texture = <tx>; AddressU = Clamp; };
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; linear float a, b; };
typedef float4 color_t;
float helper(float a, inout float b, out float c : COLOR1, uniform float d = 2);
[numthreads(8, 8, 1)]
inline float4 main(float2 uv : TEXCOORD, in VSOut v) : COLOR
{
    float4 c = tex2D(input, uv);
    color_t k = (color_t)0;
    [unroll(8)] for (int i = 0, j = 1; i < 8; i++, j += 2) { c.rgb += w[i % 3] * (float3)i; }
    [loop] while (c.a > 0 && !(c.r < 0)) c.a -= 0.1;
    do { c.r = c.r * 2; } while (c.r < 1);
    switch (i) { case 0: case 1: c = 1; break; default: discard; }
    if (c.r > 0.5) c = float4(1, 0, 0, 1); else if (c.g) ; else { return -c; }
    c = c.r > 0 ? c : c.bgra;
    c.xy = mul(c.xy, float2x2(1, 0, 0, 1))._m00_m11;
    ++c.x; c--;
    return c * amp + vector<float, 4>(1, 2, 3, 4);
}
technique T < int a = 1; > { pass P0 { PixelShader = compile ps_2_0 main(); } }
"""


def test_the_truncation_shader_parses_cleanly() -> None:
    unit = parse_ok(SHADER)
    assert [type(i).__name__ for i in unit.items].count("FunctionDecl") == 2


def test_every_token_prefix_gives_at_most_one_error_at_end_of_file() -> None:
    tokens, source = lex(SHADER)
    for n in range(len(tokens)):
        prefix = tokens[:n]
        end = prefix[-1].span.end if prefix else 0
        prefix.append(Token(TokenKind.EOF, "", source, end, end))
        diags = Diagnostics()
        parse(prefix, diags)
        shown = messages(diags)
        assert len(shown) <= 1, (source.text[:end][-60:], shown)
        if shown:
            line, col = source.line_col(end)
            assert shown == [f"{line}:{col}: X3000: syntax error: unexpected end of file"], source.text[:end][-60:]


def test_every_character_prefix_parses_without_exception_and_one_error_at_most() -> None:
    for n in range(len(SHADER) + 1):
        tokens, _ = lex(SHADER[:n])
        diags = Diagnostics()
        unit = parse(tokens, diags)
        assert isinstance(unit, ast.TranslationUnit)
        assert len(diags) <= 1, (SHADER[:n][-60:], messages(diags))


# --------------------------------------------------------------------------- fuzzing
_VOCABULARY = (
    "float float4 int void struct typedef static const in out if else for while do switch case default "
    "break return discard true x main tex2D register sampler_state technique vector S linear string "
    "( ) [ ] { } ; , : . ? = += < > <= == + - * / ! ~ ++ && | << 1 2.5 TEXCOORD c0"
)
_WORDS = [*_VOCABULARY.split(), '"s"', "#"]


def test_random_token_soup_never_raises_and_always_ends() -> None:
    rng = random.Random(2026)
    for _ in range(1500):
        text = " \n"[rng.randrange(2)].join(rng.choice(_WORDS) for _ in range(rng.randint(1, 40)))
        source = SourceFile("soup.fx", text)
        diags = Diagnostics()
        unit = parse(tokenize(source, Diagnostics()), diags)
        assert isinstance(unit, ast.TranslationUnit)
        assert len(diags) <= len(text.split()) + 1


def test_one_token_mistakes_give_few_errors() -> None:
    """Delete, insert or replace one token anywhere in a real shader: a handful of errors at most."""
    rng = random.Random(7)
    tokens, _ = lex(SHADER)
    counts = []
    for _ in range(600):
        t = rng.choice(tokens[:-1])
        word = rng.choice(_VOCABULARY.split())
        action = rng.randrange(3)
        if action == 0:
            text = SHADER[: t.span.start] + SHADER[t.span.end :]
        elif action == 1:
            text = SHADER[: t.span.start] + word + " " + SHADER[t.span.start :]
        else:
            text = SHADER[: t.span.start] + word + SHADER[t.span.end :]
        unit, diags = parse_text(text)
        assert isinstance(unit, ast.TranslationUnit)
        counts.append(len(diags))
        assert len(diags) <= 4, (text, messages(diags))
    assert sum(counts) / len(counts) < 1.5

