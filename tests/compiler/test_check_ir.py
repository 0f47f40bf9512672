"""The IR the checker builds keeps the promises of compiler/ir.py's docstring, on real shaders.

A structural validator walks every node of every module compiled from the sample library and
the book: operand types agree, conversions are explicit, calls match their overloads.
"""

from pathlib import Path

from bookshaders import BOOK_ERRORS, book_shaders
from shazzam.compiler import ir
from shazzam.compiler.driver import compile_file, compile_hlsl
from shazzam.compiler.front.convert import ErrorType
from shazzam.compiler.types import (
    ArrayType,
    ScalarKind,
    ScalarType,
    StructType,
    Type,
    VoidType,
    component_count,
    is_numeric,
    shape,
)

SAMPLES = Path(__file__).resolve().parents[2] / "samples"
BOOL = ScalarType(ScalarKind.BOOL)


def problems_in(module: ir.Module) -> list[str]:
    out: list[str] = []
    for v in module.globals:
        if v.initializer is not None:
            _expr(v.initializer, out)
            _same(v.initializer.type, v.type, f"initializer of {v.name}", out)
    for f in module.functions:
        assert f.body is not None
        _stmt(f.body, f, out)
    return out


def _same(a: Type, b: Type, what: str, out: list[str]) -> None:
    if a != b:
        out.append(f"{what}: {a} is not {b}")


def _expr(e: ir.Expr, out: list[str]) -> None:
    t = e.type
    if isinstance(t, ErrorType):
        out.append(f"error type at {e.span}")
        return
    if isinstance(e, ir.Binary):
        _expr(e.left, out)
        _expr(e.right, out)
        _same(e.left.type, e.right.type, f"operands of {e.op}", out)
        if e.op in ("<", ">", "<=", ">=", "==", "!=", "&&", "||"):
            if is_numeric(t) and (t.kind is not ScalarKind.BOOL or shape(t) != shape(e.left.type)):
                out.append(f"comparison result {t} for {e.left.type}")
        else:
            _same(t, e.left.type, f"result of {e.op}", out)
    elif isinstance(e, ir.Unary):
        _expr(e.operand, out)
        _same(t, e.operand.type, f"unary {e.op}", out)
    elif isinstance(e, ir.Assign):
        _expr(e.target, out)
        _expr(e.value, out)
        _same(e.value.type, e.target.type, "assignment", out)
        _same(t, e.target.type, "assignment result", out)
    elif isinstance(e, ir.Convert):
        _expr(e.operand, out)
        if not (is_numeric(t) and is_numeric(e.operand.type)):
            out.append(f"convert {e.operand.type} -> {t}")
    elif isinstance(e, ir.Construct):
        for a in e.args:
            _expr(a, out)
        if is_numeric(t):
            if sum(component_count(a.type) for a in e.args) != component_count(t):
                out.append(f"construct {t} from {[str(a.type) for a in e.args]}")
            if any(a.type.kind is not t.kind for a in e.args):
                out.append(f"construct {t}: argument kinds differ")
        elif isinstance(t, ArrayType):
            for a in e.args:
                _same(a.type, t.element, "array element", out)
        elif isinstance(t, StructType):
            for a, f in zip(e.args, t.fields, strict=True):
                _same(a.type, f.type, f"field {f.name}", out)
    elif isinstance(e, ir.Call):
        for a, p in zip(e.args, e.function.params, strict=True):
            _expr(a, out)
            _same(a.type, p.type, f"argument {p.name} of {e.function.name}", out)
        _same(t, e.function.return_type, f"call of {e.function.name}", out)
    elif isinstance(e, ir.IntrinsicCall):
        for a in e.args:
            _expr(a, out)
    elif isinstance(e, ir.Select):
        for x in (e.condition, e.if_true, e.if_false):
            _expr(x, out)
        _same(e.if_true.type, t, "select branch", out)
        _same(e.if_false.type, t, "select branch", out)
        if e.condition.type != BOOL and shape(e.condition.type) != shape(t):
            out.append(f"select condition {e.condition.type} for {t}")
    elif isinstance(e, ir.Index):
        _expr(e.base, out)
        _expr(e.index, out)
        if e.index.type.kind not in (ScalarKind.INT, ScalarKind.UINT) or shape(e.index.type) != (1, 1):
            out.append(f"index of type {e.index.type}")
    elif isinstance(e, ir.Swizzle | ir.MatrixElements | ir.Member):
        _expr(e.base, out)
    elif isinstance(e, ir.Sequence):
        for x in e.exprs:
            _expr(x, out)
    elif isinstance(e, ir.Const) and len(e.value) != component_count(t):
        out.append(f"constant {t} with {len(e.value)} values")


def _stmt(s: ir.Stmt, f: ir.Function, out: list[str]) -> None:
    if isinstance(s, ir.Block):
        for x in s.body:
            _stmt(x, f, out)
    elif isinstance(s, ir.Declare):
        if s.init is not None:
            _expr(s.init, out)
            _same(s.init.type, s.var.type, f"initializer of {s.var.name}", out)
    elif isinstance(s, ir.ExprStmt):
        _expr(s.expr, out)
    elif isinstance(s, ir.If):
        _expr(s.condition, out)
        _same(s.condition.type, BOOL, "if condition", out)
        _stmt(s.then, f, out)
        if s.otherwise is not None:
            _stmt(s.otherwise, f, out)
    elif isinstance(s, ir.For):
        for x in s.init:
            _stmt(x, f, out)
        if s.condition is not None:
            _expr(s.condition, out)
            _same(s.condition.type, BOOL, "for condition", out)
        for x in s.step:
            _expr(x, out)
        _stmt(s.body, f, out)
    elif isinstance(s, ir.While | ir.DoWhile):
        _expr(s.condition, out)
        _same(s.condition.type, BOOL, "loop condition", out)
        _stmt(s.body, f, out)
    elif isinstance(s, ir.Switch):
        _expr(s.selector, out)
        for c in s.cases:
            for x in c.body:
                _stmt(x, f, out)
    elif isinstance(s, ir.Return):
        if s.value is None:
            if not isinstance(f.return_type, VoidType):
                out.append(f"empty return in {f.name}")
        else:
            _expr(s.value, out)
            _same(s.value.type, f.return_type, f"return of {f.name}", out)


def test_sample_library_ir_is_well_formed():
    files = sorted(SAMPLES.rglob("*.fx"))
    assert files
    bad = {}
    for path in files:
        profile = "ps_3_0" if "ps_3_0" in path.read_text(encoding="utf-8") else "ps_2_0"
        c = compile_file(path, profile=profile)
        assert c.ok, [d.format() for d in c.diagnostics]
        found = problems_in(c.module)
        if found:
            bad[path.name] = found
    assert bad == {}


def test_book_shader_ir_is_well_formed():
    bad = {}
    for shader in book_shaders():
        if shader.name in BOOK_ERRORS:
            continue
        c = compile_hlsl(shader.source)
        found = problems_in(c.module)
        if found:
            bad[shader.name] = found
    assert bad == {}


def test_the_validator_catches_a_mismatch():
    c = compile_hlsl("float4 main(float2 uv : TEXCOORD) : COLOR { float3 v = uv.xyx; return v.xyzz; }")
    decl = c.module.entry.body.body[0]
    decl.init = decl.init.base  # float2 where a float3 belongs
    assert problems_in(c.module) == ["initializer of v: float2 is not float3"]


def test_mutated_samples_never_crash_and_what_compiles_is_well_formed():
    """Seeded word swaps (types, swizzles, intrinsics, literals) over the sample library: every
    result is diagnostics or a well-formed module, never an exception."""
    import random
    import re

    rng = random.Random(20261212)
    words = re.compile(r"\b[A-Za-z_]\w*\b|\b\d+(?:\.\d*)?\b")
    swaps = ["float", "float2", "float3", "float4", "float3x3", "float4x4", "float1x4", "int", "int2", "uint",
             "bool", "bool3", "half3", "sampler2D", "void", "xyzw", "rgb", "xx", "_m00", "_11_22", "mul",
             "lerp", "dot", "sincos", "tex2Dlod", "clip", "transpose", "0", "2.5", "3u", "-1", "true"]
    sources = [p.read_text(encoding="utf-8") for p in sorted(SAMPLES.rglob("*.fx"))][::3]
    failures = []
    for _ in range(300):
        src = rng.choice(sources)
        for _ in range(rng.randint(1, 3)):
            m = rng.choice(list(words.finditer(src)))
            src = src[: m.start()] + rng.choice(swaps) + src[m.end() :]
        for profile in ("ps_2_0", "ps_3_0"):
            try:
                c = compile_hlsl(src, profile=profile)
            except Exception as exc:  # any exception at all is the failure this test looks for
                failures.append(f"{type(exc).__name__}: {exc}")
                continue
            if c.ok and (found := problems_in(c.module)):
                failures.append("; ".join(found))
    assert failures == []
