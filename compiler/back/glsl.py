"""The GLSL back end: a checked `ir.Module` becomes a GLSL 330 core fragment shader.

The output follows the ABI of docs/ARCHITECTURE.md: `in vec2 shz_uv`, `out vec4 shz_color`,
`uniform vec4 shz_c[N]` (and `shz_i`, `shz_b` in ps_3_0), `uniform samplerXX shz_s<n>`.

Layout of the emitted program:
- every uniform becomes a GLSL global that `main` fills from the registers first (D3D's default
  column_major packing: register k holds column k of a matrix; arrays take one register, or one
  matrix's worth, per element; struct fields follow each other);
- static and const globals, then static locals (hoisted to globals), are initialised next, in
  declaration order; statics without an initialiser are zero, as in HLSL;
- then `main` builds the entry point's inputs from their semantics and calls it:
  TEXCOORDn -> (shz_uv, 0, 1) truncated to the parameter (WPF interpolates one texture coordinate
  set; every TEXCOORDn reads it); VPOS -> floor(gl_FragCoord.xy + shz_origin), the uniform giving
  where the framebuffer lies in the picture (a band of a big render); COLORn inputs -> (1, 1, 1, 1)
  (WPF's effect quad has no vertex colour: white); VFACE -> 1 (front);
- the COLOR0 result (return value, out parameter or struct field) goes to shz_color, padded to
  (x, 0, 0, 1) style when it has fewer than four components; DEPTH goes to gl_FragDepth.
Identifiers are renamed (`g_`, `l_`, `f_`, `S_`, `m_` prefixes, unique suffixes) so no HLSL name
can clash with a GLSL keyword, built-in or another scope.

Loops `compiler.loops` cannot bound get an extra iteration counter that stops them after
`LOOP_CAP` iterations, so that no shader can hang the GPU; bounded loops are plain `for`s.

Precision (docs/precision.md): "fp32" is plain GLSL. "fp16" and "fp24" round every float value
to that format (`shz_round`, see glsl_helpers.rounding): each float expression result, the
uniforms and inputs as they are read, literals (once, here in Python); integers and bools are
left alone. Every loop is capped then: a float counter that stops moving (1 + 1/4096 is 1 in
fp16) must not hang the GPU.
"""

from __future__ import annotations

import re
from collections import ChainMap
from dataclasses import dataclass, field

from .. import ir
from ..deadcode import dead_stores
from ..diagnostics import CompileError, Diagnostic, Diagnostics, Severity
from ..front.check import register_count  # the checker's layout: the registers it assigned
from ..ir_walk import children, expressions, statements
from ..loops import MAX_TRIPS, loop_bounds
from ..types import (
    ArrayType,
    MatrixType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    TextureType,
    Type,
    VectorType,
    VoidType,
    shape,
)
from .glsl_expr import XYZW, ExprEmitter, gl_size_any
from .glsl_helpers import DEPENDS, HELPERS, ROUNDED, rounding, rounding_depends
from .glsl_types import (
    UnsupportedError,
    declaration,
    float_literal,
    gl_size,
    is_array_of_arrays,
    is_native_matrix,
    sampler_dim,
    sampler_type_name,
    type_name,
    vector_name,
)
from .precision import FORMATS, FloatFormat, quantize_scalar

LOOP_CAP = MAX_TRIPS  # iterations after which a loop the compiler cannot bound is stopped (as the
# numpy reference back end does, so both agree on a capped loop)
PRECISIONS = ("fp32", "fp24", "fp16")


@dataclass(frozen=True)
class GlslShader:
    source: str
    constant_count: int  # float registers c0..c(n-1) the shader reads (0: no shz_c array)
    int_count: int
    bool_count: int
    samplers: dict[int, SamplerDim]  # sampler register -> GLSL sampler dimension (D2, D3, CUBE)
    mipmapped_samplers: frozenset[int]  # samplers read with an explicit lod, bias or gradient
    uses_vpos: bool
    uses_derivatives: bool  # ddx, ddy or fwidth


def emit_glsl(module: ir.Module, *, precision: str = "fp32", diags: Diagnostics | None = None) -> GlslShader:
    """Translate a checked module; `precision` is "fp32", "fp24" or "fp16" (docs/precision.md).

    A construct GLSL cannot express is an SZ3100 error (a back-end bug SZ3199): added to `diags`
    when given (the result is then None), else raised as CompileError.
    """
    if precision not in PRECISIONS:
        raise ValueError(f"unknown precision {precision!r} (one of {', '.join(PRECISIONS)})")
    try:
        return _emit(module, precision)
    except Exception as e:  # noqa: BLE001 (every failure becomes a diagnostic)
        if isinstance(e, UnsupportedError):
            # A construct without a span of its own (a struct member's type) is reported at the entry point.
            error = Diagnostic(Severity.ERROR, "SZ3100", e.message, e.span or (module.entry.span if module.entry else None))
        elif isinstance(e, RecursionError):  # the emitter recurses once per operator
            message = "expression nested too deeply for the GLSL back end (hundreds of operators): split it into several statements"
            error = Diagnostic(Severity.ERROR, "SZ3100", message, _deepest_expression(module))
        else:  # a back-end bug: still a diagnostic, never a traceback in the editor
            message = f"internal error in the GLSL back end ({type(e).__name__}: {e}); please report this shader"
            error = Diagnostic(Severity.ERROR, "SZ3199", message, module.entry.span if module.entry else None)
        if diags is None:
            raise CompileError([error]) from None
        diags.add(error)
        return None  # type: ignore[return-value]


def _deepest_expression(module: ir.Module):
    """The span of the statement-level expression with the deepest operand tree (found without
    recursion: it is what made the emitter recurse too deeply); the entry's span if none."""
    best, best_depth = (module.entry.span if module.entry else None), 0
    for function in module.functions:
        for statement in statements(function.body):
            for root in expressions(statement):
                stack = [(root, 1)]
                while stack:
                    e, depth = stack.pop()
                    if depth > best_depth and root.span is not None:
                        best, best_depth = root.span, depth
                    stack.extend((c, depth + 1) for c in children(e))
    return best


# --------------------------------------------------------------------------- module context
class StructNames(dict):
    """Struct type -> GLSL name, registering (nested structs first) on first use."""

    def __init__(self, taken: set[str]) -> None:
        super().__init__()
        self.order: list[StructType] = []
        self.taken = taken

    def __missing__(self, t: StructType) -> str:
        for f in t.fields:
            inner = f.type.element if isinstance(f.type, ArrayType) else f.type
            if isinstance(inner, StructType):
                _ = self[inner]
        name = unique(f"S_{clean(t.name)}", self.taken)
        self[t] = name
        self.order.append(t)
        return name


def clean(name: str) -> str:
    """`name` as the tail of a GLSL identifier: ASCII letters, digits and single underscores (GLSL
    reserves double ones). HLSL names are that already; a .ps constant table's may hold any bytes."""
    if not name.isascii() or not name.replace("_", "").isalnum():
        name = re.sub(r"[^A-Za-z0-9_]", "_", name)
    while "__" in name:
        name = name.replace("__", "_")
    return name.strip("_") or "x"


class LocalNames:
    """The names one function may not reuse: the module's (shared, read live) and its own. A
    copy of the module's per function made n functions cost n**2."""

    __slots__ = ("shared", "own")

    def __init__(self, shared: set[str]) -> None:
        self.shared, self.own = shared, set()

    def __contains__(self, name: object) -> bool:
        return name in self.own or name in self.shared

    def add(self, name: str) -> None:
        self.own.add(name)


def unique(name: str, taken: set[str] | LocalNames) -> str:
    candidate, n = name, 1
    while candidate in taken:
        n += 1
        candidate = f"{name}_{n}"
    taken.add(candidate)
    return candidate


@dataclass
class ModuleContext:
    """What all functions of one module share while they are emitted."""

    precision: str
    taken: set[str] = field(default_factory=set)
    structs: StructNames = field(init=False)
    functions: dict[ir.Function, str] = field(default_factory=dict)
    helpers: dict[tuple[str, str], str] = field(default_factory=dict)
    mipmapped: set[int] = field(default_factory=set)
    mipmap_all: bool = False
    uses_derivatives: bool = False
    bounds: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.structs = StructNames(self.taken)

    @property
    def reduced(self) -> FloatFormat | None:
        """The format floats are rounded to; None in fp32 (nothing is rounded)."""
        return None if self.precision == "fp32" else FORMATS[self.precision]

    def rounded(self, text: str, t: Type) -> str:
        """The one place every float intermediate passes: `shz_round(text)` in fp16/fp24."""
        if self.reduced is None or not is_float_value(t):
            return text
        return f"{self.helper('shz_round', type_name(t, self.structs))}({text})"

    def float_text(self, x: float) -> str:
        """A float literal, rounded once here (not at run time) to the precision's format."""
        return float_literal(self.constant(x))

    def constant(self, x: float) -> float:
        return x if self.reduced is None else quantize_scalar(x, self.reduced)

    def helper(self, name: str, gl_type: str) -> str:
        """Request helper `name` for a GLSL type; returns the GLSL function name to call."""
        key = (name, gl_type)
        if key not in self.helpers:
            if name in DEPENDS:
                self.helper(DEPENDS[name], gl_type)
            if name == "shz_round":
                inner = rounding_depends(gl_type)
                if inner is not None:
                    self.helper("shz_round", inner)
                self.helpers[key] = rounding(gl_type, self.reduced)  # type: ignore[arg-type]
            elif self.reduced is not None and name in ROUNDED:
                rounder_type = ROUNDED[name] or gl_type
                self.helper("shz_round", rounder_type)
                self.helpers[key] = HELPERS[name](gl_type, lambda text: f"shz_round({text})")
            else:
                self.helpers[key] = HELPERS[name](gl_type)
        return "shz_sel" if name == "shz_selv" else name

    def field_name(self, name: str) -> str:
        return f"m_{clean(name)}"

    def function_name(self, fn: ir.Function) -> str:
        return self.functions[fn]


# --------------------------------------------------------------------------- statements
class FunctionEmitter:
    """One GLSL function body: statements, local names and the temporaries its expressions need."""

    def __init__(self, ctx: ModuleContext, global_names: dict[ir.Variable, str]) -> None:
        self.ctx = ctx
        # The module's names under the function's own, both unchanged for other functions.
        self.names: ChainMap[ir.Variable, str] = ChainMap({}, global_names)
        self.local_taken = LocalNames(ctx.taken)
        self.temps: list[str] = []
        self.lines: list[str] = []
        self.depth = 1
        self.loop_counter = 0
        self.ex = ExprEmitter(ctx, self.names, self.new_temp)
        self.dead: set[int] = set()  # ids of the stores nothing reads (compiler.deadcode), left out

    def new_temp(self, t: Type) -> str:
        name = unique(f"shz_t{len(self.temps)}", self.local_taken)
        self.temps.append(f"{declaration(t, name, self.ctx.structs)};")
        return name

    def local(self, var: ir.Variable) -> str:
        name = unique(f"l_{clean(var.name)}", self.local_taken)
        self.names[var] = name
        return name

    def line(self, text: str) -> None:
        self.lines.append("    " * self.depth + text)

    def body_text(self) -> list[str]:
        return ["    " + t for t in self.temps] + self.lines

    # ----------------------------------------------------------------------- statements
    def stmt(self, s: ir.Stmt) -> None:
        getattr(self, "_" + type(s).__name__)(s)

    def block(self, s: ir.Stmt) -> None:
        """A statement as a braced block (the body of if/for/while)."""
        self.lines[-1] += " {"
        self.depth += 1
        for inner in s.body if isinstance(s, ir.Block) else [s]:
            self.stmt(inner)
        self.depth -= 1
        self.line("}")

    def _Block(self, s: ir.Block) -> None:
        self.line("{")
        self.depth += 1
        for inner in s.body:
            self.stmt(inner)
        self.depth -= 1
        self.line("}")

    def _Declare(self, s: ir.Declare) -> None:
        if s.var.kind is ir.VarKind.STATIC_LOCAL:
            return  # hoisted to a global, initialised at the start of main
        live = s.init is not None and id(s) not in self.dead
        init = self.ex.ex(s.init) if live else zero_value(s.var.type, self.ctx)
        name = self.local(s.var)  # after the initialiser: `float x = x;` reads an outer x
        self.line(f"{declaration(s.var.type, name, self.ctx.structs, s.span)} = {init};")

    def _ExprStmt(self, s: ir.ExprStmt) -> None:
        if id(s) in self.dead:
            return
        self.line(f"{self.ex.statement(s.expr)};")

    def _If(self, s: ir.If) -> None:
        self.line(f"if ({self.ex.ex(s.condition)})")
        self.block(s.then)
        if s.otherwise is not None:
            self.line("else")
            self.block(s.otherwise)

    def cap(self, s: ir.Stmt, condition: str | None) -> str | None:
        """The loop condition, with an iteration cap when the loop has no static bound.

        In reduced precision every loop is capped: its static bound was counted in float32.
        """
        if self.ctx.bounds.get(s) is not None and self.ctx.reduced is None:
            return condition
        counter = unique(f"shz_loop{self.loop_counter}", self.local_taken)
        self.loop_counter += 1
        self.line(f"int {counter} = 0;")
        # Tested before each body: at most LOOP_CAP bodies (a do loop's first body is untested).
        capped = f"++{counter} < {LOOP_CAP}" if isinstance(s, ir.DoWhile) else f"{counter}++ < {LOOP_CAP}"
        return capped if condition is None else f"{condition} && ({capped})"

    def _For(self, s: ir.For) -> None:
        for init in s.init:  # HLSL's for-init variables stay visible after the loop
            self.stmt(init)
        cond = self.ex.ex(s.condition) if s.condition is not None else None
        cond = self.cap(s, cond)
        step = ", ".join(self.ex.statement(x) for x in s.step)
        self.line(f"for (; {cond or ''}; {step})")
        self.block(s.body)

    def _While(self, s: ir.While) -> None:
        cond = self.cap(s, self.ex.ex(s.condition))
        self.line(f"while ({cond})")
        self.block(s.body)

    def _DoWhile(self, s: ir.DoWhile) -> None:
        cond = self.cap(s, self.ex.ex(s.condition))
        self.line("do")
        self.block(s.body)
        self.lines[-1] += f" while ({cond});"

    def _Switch(self, s: ir.Switch) -> None:
        self.line(f"switch ({self.ex.ex(s.selector)}) {{")
        for i, case in enumerate(s.cases):
            for label in case.labels:
                self.line("default:" if label is None else f"case {label}:")
            self.depth += 1
            for inner in case.body:
                self.stmt(inner)
            if i == len(s.cases) - 1 and not case.body:
                self.line("break;")  # GLSL rejects a label that ends the switch
            self.depth -= 1
        self.line("}")

    def _Break(self, s: ir.Break) -> None:
        self.line("break;")

    def _Continue(self, s: ir.Continue) -> None:
        self.line("continue;")

    def _Discard(self, s: ir.Discard) -> None:
        self.line("discard;")

    def _Return(self, s: ir.Return) -> None:
        self.line("return;" if s.value is None else f"return {self.ex.ex(s.value)};")


def is_float_value(t: Type) -> bool:
    """A float scalar, vector or matrix: what precision rounding applies to."""
    return isinstance(t, ScalarType | VectorType | MatrixType) and t.kind.is_float


def zero_value(t: Type, ctx: ModuleContext) -> str:
    if isinstance(t, ArrayType):
        inner = zero_value(t.element, ctx)
        return f"{type_name(t, ctx.structs)}({', '.join([inner] * t.length)})"
    if isinstance(t, StructType):
        return f"{ctx.structs[t]}({', '.join(zero_value(f.type, ctx) for f in t.fields)})"
    if isinstance(t, SamplerType):
        raise UnsupportedError("a sampler variable needs a sampler")
    kind = t.kind  # type: ignore[attr-defined]
    zero = "false" if kind is ScalarKind.BOOL else ("0.0" if kind.is_float else ("0u" if kind is ScalarKind.UINT else "0"))
    name = type_name(t, ctx.structs)
    return zero if gl_size_any(t) == 1 else f"{name}({zero})"


# --------------------------------------------------------------------------- registers
def read_registers(t: Type, kind: str, index: int, ctx: ModuleContext) -> str:
    """The GLSL value of a uniform of type t stored from register `index` of bank `kind` on."""
    if isinstance(t, ArrayType):
        step = register_count(t.element, kind)
        parts = [read_registers(t.element, kind, index + i * step, ctx) for i in range(t.length)]
        return f"{type_name(t, ctx.structs)}({', '.join(parts)})"
    if isinstance(t, StructType):
        parts = []
        for f in t.fields:
            parts.append(read_registers(f.type, kind, index, ctx))
            index += register_count(f.type, kind)
        return f"{ctx.structs[t]}({', '.join(parts)})"
    if isinstance(t, SamplerType):
        raise UnsupportedError("samplers are not constants")
    tkind = t.kind  # type: ignore[attr-defined]
    if kind == "b":
        n = gl_size(t)
        comps = [f"(shz_b[{index + i}] != 0)" for i in range(n)]
        return comps[0] if n == 1 else f"bvec{n}({', '.join(comps)})"
    bank = "shz_i" if kind == "i" else "shz_c"
    if isinstance(t, MatrixType):
        rows, cols = shape(t)
        comps = [f"{bank}[{index + c}].{XYZW[r]}" for r in range(rows) for c in range(cols)]
        value = f"{type_name(t, ctx.structs)}({', '.join(comps)})" if len(comps) > 1 else comps[0]
        src = MatrixType(ScalarKind.FLOAT if kind == "c" else ScalarKind.INT, rows, cols)
    else:
        n = gl_size(t)
        value = f"{bank}[{index}]" + ("" if n == 4 else "." + XYZW[:n])
        src = VectorType(ScalarKind.FLOAT if kind == "c" else ScalarKind.INT, n)
    value = ctx.rounded(value, src)  # a float constant register holds the shader's float format
    if tkind is ScalarKind.BOOL and kind == "c":
        zero = "0.0" if gl_size(t) == 1 else f"{vector_name(ScalarKind.FLOAT, gl_size(t))}(0.0)"
        return f"({value} != {zero})" if gl_size(t) == 1 else f"notEqual({value}, {zero})"
    if vector_name(tkind, 1) != vector_name(src.kind, 1):
        if is_native_matrix(t):
            raise UnsupportedError(f"{t} uniforms are not supported by the GLSL back end")
        return f"{vector_name(tkind, gl_size(t))}({value})"
    return value


# --------------------------------------------------------------------------- entry point
_COLOR0 = {"COLOR", "COLOR0", "SV_TARGET", "SV_TARGET0"}
_DEPTH = {"DEPTH", "DEPTH0", "SV_DEPTH"}


def input_value(semantic: str | None, t: Type, ctx: ModuleContext, flags: dict[str, bool]) -> str:
    """The value an entry-point input with this semantic receives."""
    if isinstance(t, StructType):
        parts = [input_value(f.semantic, f.type, ctx, flags) for f in t.fields]
        return f"{ctx.structs[t]}({', '.join(parts)})"
    if isinstance(t, ArrayType) or not hasattr(t, "kind"):
        return zero_value(t, ctx)
    sem = (semantic or "").upper()
    n = gl_size_any(t) if not is_native_matrix(t) else 0
    if n == 0:
        return zero_value(t, ctx)
    if sem.startswith("TEXCOORD"):
        full = ["shz_uv.x", "shz_uv.y", "0.0", "1.0"]
    elif sem in ("VPOS", "SV_POSITION", "POSITION", "POSITION0"):
        flags["vpos"] = True
        full = ["floor(gl_FragCoord.x + shz_origin.x)", "floor(gl_FragCoord.y + shz_origin.y)", "0.0", "1.0"]
    elif sem.startswith("COLOR") or sem == "VFACE":
        full = ["1.0", "1.0", "1.0", "1.0"]
    else:
        full = ["0.0", "0.0", "0.0", "0.0"]
    comps = full[:n] if n <= 4 else full + ["0.0"] * (n - 4)
    value = comps[0] if n == 1 else f"{vector_name(ScalarKind.FLOAT, n)}({', '.join(comps)})"
    if sem.startswith("TEXCOORD") and n == 2:
        value = "shz_uv"
    if full[0] not in ("0.0", "1.0") and n <= 4:  # an interpolated value or a pixel position, not a constant
        value = ctx.rounded(value, VectorType(ScalarKind.FLOAT, n))
    if t.kind is not ScalarKind.FLOAT and vector_name(t.kind, 1) != "float":  # type: ignore[attr-defined]
        value = f"{vector_name(t.kind, n)}({value})"  # type: ignore[attr-defined]
    return value


def to_color(value: str, t: Type) -> str:
    """An output of any numeric shape as the vec4 shz_color: missing components are (0, 0, 0, 1)."""
    if is_native_matrix(t):
        return f"vec4({value})"  # its first four components, row-major
    n = gl_size(t)
    if vector_name(t.kind, 1) != "float":  # type: ignore[attr-defined]
        value = f"{vector_name(ScalarKind.FLOAT, n)}({value})"
    if n >= 4:
        return value
    return f"vec4({value}, {', '.join(['0.0', '0.0', '0.0', '1.0'][n:])})"


def outputs(semantic: str | None, t: Type, value: str) -> list[tuple[str, str, Type]]:
    """(semantic, GLSL expression, type) of every output in a return value or out parameter."""
    if isinstance(t, StructType):
        found = []
        for f in t.fields:
            found.extend(outputs(f.semantic, f.type, f"{value}.m_{clean(f.name)}"))
        return found
    return [((semantic or "").upper(), value, t)]


# --------------------------------------------------------------------------- module
def _emit(module: ir.Module, precision: str) -> GlslShader:
    ctx = ModuleContext(precision)
    ctx.bounds = loop_bounds(module)
    entry = module.entry
    if entry is None or entry.body is None:
        raise UnsupportedError("the module has no entry point")

    # Names: functions and globals first, so locals (and temporaries) never shadow them.
    for fn in module.functions:
        ctx.functions[fn] = unique(f"f_{clean(fn.name)}", ctx.taken)
    global_names: dict[ir.Variable, str] = {}
    samplers: dict[int, SamplerDim] = {}
    sampler_decls: list[str] = []
    counts = {"c": 0, "i": 0, "b": 0}
    uniform_inits: list[tuple[ir.Variable, str]] = []
    dims = _sampler_uses(module)
    for var in module.globals:
        if var.kind is not ir.VarKind.UNIFORM:
            global_names[var] = unique(f"g_{clean(var.name)}", ctx.taken)
            continue
        base_t = var.type.element if isinstance(var.type, ArrayType) else var.type
        if isinstance(base_t, SamplerType):
            if var.register is None:
                continue
            length = var.type.length if isinstance(var.type, ArrayType) else 1
            dim = dims.get(var, sampler_dim(base_t))
            for k in range(length):
                index = var.register.index + k
                if index in samplers:  # two names for one register (a .ps's table and its code): one uniform
                    continue
                samplers[index] = dim
                sampler_decls.append(f"uniform {sampler_type_name(dim)} shz_s{index};")
            global_names[var] = f"shz_s{var.register.index}"
            continue
        if var.register is None or var.register.kind not in counts or isinstance(base_t, TextureType):
            continue  # no value to read: an unused uniform without a register, or a texture object
        kind = var.register.kind
        counts[kind] = max(counts[kind], var.register.index + register_count(var.type, kind))
        global_names[var] = unique(f"g_{clean(var.name)}", ctx.taken)
        uniform_inits.append((var, read_registers(var.type, kind, var.register.index, ctx)))

    static_locals = [
        d for fn in module.functions for d in statements(fn.body)
        if isinstance(d, ir.Declare) and d.var.kind is ir.VarKind.STATIC_LOCAL
    ]
    for decl in static_locals:
        global_names[decl.var] = unique(f"g_{clean(decl.var.name)}", ctx.taken)

    # Function bodies.
    function_texts: list[str] = []
    for fn in module.functions:
        if fn.body is None:
            continue
        fe = FunctionEmitter(ctx, global_names)
        params = []
        for p in fn.params:
            qualifier = {ir.Direction.IN: "", ir.Direction.OUT: "out ", ir.Direction.INOUT: "inout "}[p.direction]
            params.append(qualifier + declaration(p.type, fe.local(p), ctx.structs, p.span))
        fe.dead = dead_stores(fn.body)
        for s in fn.body.body:
            fe.stmt(s)
        if not isinstance(fn.return_type, VoidType) and not (fn.body.body and isinstance(fn.body.body[-1], ir.Return)):
            # A path that runs off the end (past an endless loop's cap, say) returns zero, as in
            # the reference; GLSL compilers refuse a value function without a return statement.
            fe.line(f"return {zero_value(fn.return_type, ctx)};")
        ret = type_name(fn.return_type, ctx.structs, fn.span)
        function_texts.append(f"{ret} {ctx.functions[fn]}({', '.join(params)}) {{")
        function_texts.extend(fe.body_text())
        function_texts.append("}")

    main, uses_vpos = _main(module, entry, ctx, global_names, uniform_inits, static_locals)

    # Assembly.
    out = ["#version 330 core", "in vec2 shz_uv;", "out vec4 shz_color;"]
    if _uses_arrays_of_arrays(module):
        out.insert(1, "#extension GL_ARB_arrays_of_arrays : require")  # HLSL's float k[3][3]
    if counts["c"]:
        out.append(f"uniform vec4 shz_c[{counts['c']}];")
    if counts["i"]:
        out.append(f"uniform ivec4 shz_i[{counts['i']}];")
    if counts["b"]:
        out.append(f"uniform int shz_b[{counts['b']}];")
    if uses_vpos:
        out.append("uniform vec2 shz_origin;")
    out.extend(sampler_decls)
    global_decls = []
    for var, name in global_names.items():
        if name.startswith("shz_s"):
            continue
        global_decls.append(f"{declaration(var.type, name, ctx.structs, var.span)};")
    for t in ctx.structs.order:  # registered while emitting everything above
        fields = " ".join(f"{declaration(f.type, ctx.field_name(f.name), ctx.structs)};" for f in t.fields)
        out.append(f"struct {ctx.structs[t]} {{ {fields} }};")
    out.extend(global_decls)
    out.extend(ctx.helpers.values())
    out.extend(function_texts)
    out.extend(main)
    mipmapped = frozenset(samplers) if ctx.mipmap_all else frozenset(ctx.mipmapped & set(samplers))
    return GlslShader(
        source="\n".join(out) + "\n",
        constant_count=counts["c"],
        int_count=counts["i"],
        bool_count=counts["b"],
        samplers=dict(sorted(samplers.items())),
        mipmapped_samplers=mipmapped,
        uses_vpos=uses_vpos,
        uses_derivatives=ctx.uses_derivatives,
    )


def _main(
    module: ir.Module,
    entry: ir.Function,
    ctx: ModuleContext,
    global_names: dict[ir.Variable, str],
    uniform_inits: list[tuple[ir.Variable, str]],
    static_locals: list[ir.Declare],
) -> tuple[list[str], bool]:
    fe = FunctionEmitter(ctx, global_names)
    for var, value in uniform_inits:
        fe.line(f"{global_names[var]} = {value};")
    for var in module.globals:
        if var.kind in (ir.VarKind.STATIC_GLOBAL, ir.VarKind.CONST_GLOBAL):
            init = fe.ex.ex(var.initializer) if var.initializer is not None else zero_value(var.type, ctx)
            fe.line(f"{global_names[var]} = {init};")
    for decl in static_locals:
        source = decl.init if decl.init is not None else decl.var.initializer
        init = fe.ex.ex(source) if source is not None else zero_value(decl.var.type, ctx)
        fe.line(f"{global_names[decl.var]} = {init};")

    flags = {"vpos": False}
    args = []
    results: list[tuple[str, str, Type]] = []
    for p in entry.params:
        name = fe.local(p)
        if p.direction is ir.Direction.OUT:
            fe.line(f"{declaration(p.type, name, ctx.structs)} = {zero_value(p.type, ctx)};")
        else:
            fe.line(f"{declaration(p.type, name, ctx.structs)} = {input_value(p.semantic, p.type, ctx, flags)};")
        if p.direction is not ir.Direction.IN:
            results.extend(outputs(p.semantic, p.type, name))
        args.append(name)
    call = f"{ctx.functions[entry]}({', '.join(args)})"
    if isinstance(entry.return_type, VoidType):
        fe.line(f"{call};")
    else:
        result = unique("shz_result", fe.local_taken)
        fe.line(f"{declaration(entry.return_type, result, ctx.structs)} = {call};")
        results = outputs(entry.return_semantic, entry.return_type, result) + results
    color = next((r for r in results if r[0] in _COLOR0), None)
    fe.line(f"shz_color = {to_color(color[1], color[2]) if color else 'vec4(0.0)'};")
    depth = next((r for r in results if r[0] in _DEPTH), None)
    if depth is not None:
        fe.line(f"gl_FragDepth = float({depth[1]});")
    return ["void main() {", *fe.body_text(), "}"], flags["vpos"]


def _uses_arrays_of_arrays(module: ir.Module) -> bool:
    types = [v.type for v in module.globals]
    for fn in module.functions:
        types += [p.type for p in fn.params] + [fn.return_type]
        types += [d.var.type for d in statements(fn.body) if isinstance(d, ir.Declare)]
    seen: list[Type] = []
    while types:
        t = types.pop()
        if is_array_of_arrays(t):
            return True
        if isinstance(t, StructType) and t not in seen:
            seen.append(t)
            types += [f.type for f in t.fields]
        elif isinstance(t, ArrayType):
            types.append(t.element)
    return False


def _sampler_uses(module: ir.Module) -> dict[ir.Variable, SamplerDim]:
    """Generic `sampler` declarations take the dimension of the texture function that reads them."""
    found: dict[ir.Variable, SamplerDim] = {}

    def visit_expr(e: ir.Expr) -> None:
        if isinstance(e, ir.IntrinsicCall) and e.args and isinstance(e.args[0], ir.VarRef):
            var = e.args[0].var
            if isinstance(var.type, SamplerType) and var.type.dim is SamplerDim.GENERIC:
                if e.name.startswith("tex3D"):
                    found[var] = SamplerDim.D3
                elif e.name.startswith("texCUBE"):
                    found[var] = SamplerDim.CUBE
        for c in children(e):
            visit_expr(c)

    for fn in module.functions:
        for s in statements(fn.body):
            for e in expressions(s):
                visit_expr(e)
    return found


__all__ = ["GlslShader", "LOOP_CAP", "emit_glsl"]
