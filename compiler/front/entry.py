"""The entry point: its inputs, its outputs and its `uniform` parameters, as fxc checks them.

- Outputs: COLOR / COLOR0 / SV_Target (the one WPF reads) is a float4; a float, float2 or float3
  (which fxc accepts) is padded to float4(x, 0, 0, 1)-style with a warning (SZ0502). COLOR1..3
  and DEPTH are D3D9 outputs WPF ignores. Every output needs a semantic (X3503).
- Inputs: TEXCOORDn and COLORn in every profile; VPOS, VFACE and SV_Position in ps_3_0. Every input
  needs a semantic (X3502) whether it is read or not, as in fxc. An input the profile cannot
  provide (a vertex shader's POSITION, NORMAL, or VFACE in ps_2_0) is fxc's X4502 only when the
  shader reads it: fxc lays out the input registers after dead code is gone, so the transition
  effects that declare `float4 Position : POSITION;` in their input struct and read only the
  texture coordinate compile. Such an input is left out with a warning (SZ0503); its value is
  never used, so the back ends may give it anything.
- `uniform` parameters (`float4 main(float2 uv : TEXCOORD, uniform float scale) : COLOR`) are
  constants, as fxc makes them: they become uniform globals (module.uniform_parameters) that take
  the next free registers after the globals. No property of a WPF wrapper sets them (compiler.effect
  warns); they read 0.
"""

from __future__ import annotations

from .. import ir
from ..ir_walk import LVALUE_PARTS, children, expressions, statements
from ..source import Span
from ..types import MatrixType, ScalarType, StructType, Type, VectorType, VoidType, component_count
from .convert import is_error
from .scope import Ctx, FunctionInfo

_INPUT_SEMANTICS = ("TEXCOORD", "COLOR", "VPOS", "VFACE", "SV_POSITION")
_OUTPUT_SEMANTICS = ("COLOR", "COLOR0", "SV_TARGET", "SV_TARGET0")
W_COLOR_NOT_FLOAT4 = "SZ0502"
E_UNSUPPORTED_OUTPUT = "SZ0504"  # ours: an array as the colour (fxc would spread it over COLOR0..n)
W_UNREAD_INPUT = "SZ0503"


def find_entry(ctx: Ctx, name: str, end: Span | None = None) -> FunctionInfo | None:
    """The entry point's FunctionInfo; missing, it is X3501 at `end` (the end of the file: fxc
    finds out there)."""
    defined = [f for f in ctx.functions.get(name, []) if f.defined]
    if not defined:
        ctx.diags.error("X3501", f"'{name}': entrypoint not found", end, *_entry_candidates(ctx))
        return None
    return defined[0]


def _entry_candidates(ctx: Ctx) -> list[tuple[str, Span | None]]:
    """Notes naming the functions that look like pixel shader entry points: they write a colour
    or depth semantic, as a result, an `out` parameter or a member of the struct they return (a
    vertex shader beside them, writing POSITION, is none)."""
    notes = []
    for infos in ctx.functions.values():
        for info in infos:
            fn = info.function
            if info.defined and _writes_pixel_output(fn):
                notes.append((f"'{fn.name}' looks like an entry point: name it with --entry {fn.name}, the Settings "
                              f"panel's entry point, or a '/// <entry>{fn.name}</entry>' line", fn.span))
    return notes


def _is_pixel_output(semantic: str | None) -> bool:
    name = (semantic or "").upper().rstrip("0123456789")
    return name in ("COLOR", "SV_TARGET", "DEPTH", "SV_DEPTH")


def _pixel_outputs(struct: StructType) -> bool:
    """A struct a pixel shader returns: colour or depth members and no POSITION (a vertex
    shader's output struct carries a COLOR0 too, beside its POSITION)."""
    semantics = [(f.semantic or "").upper() for f in struct.fields]
    return any(_is_pixel_output(s) for s in semantics) and not any(
        s.rstrip("0123456789") in ("POSITION", "SV_POSITION") for s in semantics)


def _writes_pixel_output(fn: ir.Function) -> bool:
    if _is_pixel_output(fn.return_semantic):
        return True
    if fn.return_semantic is None and isinstance(fn.return_type, StructType) and _pixel_outputs(fn.return_type):
        return True
    return any(_is_pixel_output(p.semantic) and p.direction is not ir.Direction.IN for p in fn.params)


def take_uniform_parameters(info: FunctionInfo) -> list[ir.Variable]:
    """The entry point's `uniform` parameters, made uniform globals (and no longer parameters):
    the function body refers to the same variables, so every back end reads them as constants."""
    fn = info.function
    taken = [var for var, _ in info.uniform_params]
    fn.params = [p for p in fn.params if all(p is not v for v in taken)]
    for var in taken:
        var.kind = ir.VarKind.UNIFORM
        var.direction = ir.Direction.IN
    return taken


def check_entry(ctx: Ctx, info: FunctionInfo) -> None:
    fn = info.function
    outputs = 0
    if fn.return_semantic is not None:
        outputs += _check_output(ctx, fn.return_type, fn.return_semantic, fn.span)
    elif isinstance(fn.return_type, StructType):
        outputs += _check_struct_io(ctx, fn, fn.return_type, output=True)
    elif not isinstance(fn.return_type, VoidType) and not is_error(fn.return_type):
        ctx.diags.error("X3503", f"'{fn.name}': function return value missing semantics", fn.span)
        return
    for p in fn.params:
        if p.direction is not ir.Direction.IN:
            if isinstance(p.type, StructType) and p.semantic is None:
                outputs += _check_struct_io(ctx, fn, p.type, output=True)
            elif p.semantic is None:
                ctx.diags.error("X3503", f"'{fn.name}': output parameter '{p.name}' missing semantics", p.span)
                outputs += 1
            else:
                outputs += _check_output(ctx, p.type, p.semantic, p.span)
            if p.direction is ir.Direction.OUT:
                continue
        if isinstance(p.type, StructType) and p.semantic is None:
            whole, members = _reads(fn, p, frozenset())
            _check_struct_io(ctx, fn, p.type, output=False, read=None if whole else members)
        elif p.semantic is None:
            ctx.diags.error("X3502", f"'{fn.name}': input parameter '{p.name}' missing semantics", p.span)
        elif _input_problem(ctx, p.semantic) is not None:  # whether it is read only picks the diagnostic
            whole, members = _reads(fn, p, frozenset())  # (a walk of the whole entry point)
            _check_input(ctx, p.semantic, p.span, whole or bool(members), f"'{p.name}'")
    if outputs == 0 and not ctx.diags.has_errors:
        ctx.diags.error("X3503", f"'{fn.name}': the entry point writes no COLOR output", fn.span)


def _check_output(ctx: Ctx, t: Type, semantic: str, span: Span | None) -> int:
    if semantic not in _OUTPUT_SEMANTICS and not semantic.startswith(("COLOR", "DEPTH", "SV_TARGET", "SV_DEPTH")):
        ctx.diags.error("X4502", f"invalid {ctx.profile} output semantic '{semantic}'", span)
        return 0
    if semantic not in _OUTPUT_SEMANTICS:
        return 0  # DEPTH, COLOR1..3: allowed by D3D9, not one WPF reads
    if is_error(t):
        return 1
    if isinstance(t, VectorType) and t.size == 4 and t.kind.is_float:
        return 1
    if isinstance(t, ScalarType | VectorType | MatrixType):  # fxc accepts these; WPF reads a float4
        n = component_count(t)
        shown = ", ".join(["x", "y", "z", "w"][: min(n, 4)] + ["0", "0", "1"][max(n, 1) - 1:] if n < 4 else [])
        what = f"float4({shown})" if n < 4 else "its first four components as a float4"
        ctx.diags.warning(W_COLOR_NOT_FLOAT4, f"the {semantic} output is a {t}, not a float4: the previews show "
                          f"{what}; return a float4 to say what WPF gets", span)
        return 1
    ctx.diags.error(E_UNSUPPORTED_OUTPUT, f"a {semantic} output of type {t} is not supported (return a float4)", span)
    return 1


def _input_problem(ctx: Ctx, semantic: str) -> str | None:
    """Why `semantic` is no input of the profile ("" when it is none of any), or None: it is one."""
    base = semantic.rstrip("0123456789")
    if base not in _INPUT_SEMANTICS:
        return ""
    if base in ("VPOS", "VFACE", "SV_POSITION") and ctx.shader_model < 3:
        return ": it needs ps_3_0"
    return None


def _check_input(ctx: Ctx, semantic: str, span: Span | None, read: bool, what: str) -> None:
    why = _input_problem(ctx, semantic)
    if why is None:
        return
    if read:
        ctx.diags.error("X4502", f"invalid {ctx.profile} input semantic '{semantic}'{why}", span)
    else:
        ctx.diags.warning(W_UNREAD_INPUT, f"{what} has the semantic '{semantic}', which is no {ctx.profile} input{why}; "
                          "the shader never reads it, so it is left out (as fxc does)", span)


def _check_struct_io(ctx: Ctx, fn: ir.Function, st: StructType, *, output: bool,
                     read: set[str] | None = None) -> int:
    """Outputs counted; `read`: the input members the shader reads (None: all of them)."""
    count = 0
    for f in st.fields:
        span = ctx.field_spans.get((st.name, f.name), fn.span)
        if f.semantic is None:
            code, what = ("X3503", "output") if output else ("X3502", "input")
            ctx.diags.error(code, f"'{fn.name}': {what} member '{f.name}' of '{st.name}' missing semantics", span)
        elif output:
            count += _check_output(ctx, f.type, f.semantic, fn.span)
        else:
            _check_input(ctx, f.semantic, span, read is None or f.name in read, f"member '{f.name}' of '{st.name}'")
    return count


def _reads(fn: ir.Function, var: ir.Variable, seen: frozenset[int]) -> tuple[bool, set[str]]:
    """What `fn` reads of its parameter `var`: (the whole value, the struct members read).

    Writes are no reads (`input.uv = ...`); a struct passed whole to a function counts as what
    that function reads of its parameter, as fxc sees it after inlining."""
    whole = False
    members: set[str] = set()
    pending: list[tuple[ir.Expr, bool]] = [(e, True) for st in statements(fn.body) for e in expressions(st)]
    pending.reverse()  # popped in source order: most shaders read their input first
    # once the whole value is read the members no longer matter (the caller asks no more): stop there
    while pending and not whole:  # (expression, read?): a loop, not recursion, so that long sums are fine
        e, read = pending.pop()
        if not read:  # an l-value is written, not read: only its indices are read
            while isinstance(e, LVALUE_PARTS):
                if isinstance(e, ir.Index):
                    pending.append((e.index, True))
                e = e.base
        elif isinstance(e, ir.Member) and isinstance(e.base, ir.VarRef) and e.base.var is var:
            members.add(e.field)
        elif isinstance(e, ir.VarRef):
            whole = whole or e.var is var
        elif isinstance(e, ir.Assign):
            pending += [(e.target, False), (e.value, True)]
        elif isinstance(e, ir.Call):
            for a, p in zip(e.args, e.function.params, strict=False):
                if isinstance(a, ir.VarRef) and a.var is var and p.direction is not ir.Direction.OUT \
                        and e.function.body is not None and id(e.function) not in seen:
                    inner_whole, inner = _reads(e.function, p, seen | {id(e.function)})
                    whole = whole or inner_whole
                    members.update(inner)
                else:
                    pending.append((a, p.direction is not ir.Direction.OUT))
        elif isinstance(e, ir.IntrinsicCall):
            pending += [(a, i not in e.out_args) for i, a in enumerate(e.args)]
        else:
            pending += [(c, True) for c in children(e)]
    return whole, members


__all__ = ["check_entry", "find_entry", "take_uniform_parameters"]
