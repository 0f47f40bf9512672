"""The type checker: `ast.TranslationUnit` -> `ir.Module`, with HLSL's (fxc's) rules.

Top-level work lives here: globals and their registers, functions (overloads, prototypes,
recursion, control paths, out parameters) and the entry point. The rest of the checker:
- check_expr.py: expressions, swizzles, l-values, calls and overload resolution;
- initializers.py: `{...}` lists; check_stmt.py: statements, locals, struct and typedef declarations;
- convert.py: implicit/explicit conversions and their costs; intrinsics.py: the intrinsic table;
- typenames.py: written types; dynamic.py: ps_2_x loops bounded by uniforms; scope.py: the state.
Diagnostics use fxc's codes and wording where fxc has them (SZ#### otherwise), and an expression
that failed has the ERROR type, which keeps one mistake to one message.
"""

from __future__ import annotations

from .. import ir
from ..diagnostics import Diagnostics
from ..ir_walk import children, expressions, statements, written_variables
from ..source import Span
from ..types import (
    ArrayType,
    MatrixType,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    TextureType,
    Type,
    VoidType,
    is_numeric,
    type_of,
)
from . import ast
from .check_expr import check_expr, coerce, resolve_type
from .check_stmt import (
    always_returns,
    check_block,
    declare_struct,
    declare_typedef,
    variable_type,
)
from .convert import ERROR, ErrorType, is_error
from .entry import check_entry, find_entry, take_uniform_parameters
from .initializers import check_initializer
from .scope import Ctx, FunctionInfo

PROFILES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")

# WPF's limits (ShaderEffect): fxc allows more, WPF refuses to load the shader.
_LIMITS = {2: {"c": 32, "s": 4}, 3: {"c": 224, "s": 8, "i": 16, "b": 16}}
# The D3D9 register files themselves (fxc's limits): a uniform that does not fit is an error (X4507).
_REGISTER_FILES = {2: {"c": 32, "s": 16}, 3: {"c": 224, "s": 16, "i": 16, "b": 16}}
_BANK_NAMES = {"c": "constant", "s": "sampler", "i": "integer constant", "b": "bool constant"}
# enum members as module names, for what runs per function and parameter (an enum class lookup costs a call)
_PARAM = ir.VarKind.PARAM
_IN, _OUT, _INOUT = ir.Direction.IN, ir.Direction.OUT, ir.Direction.INOUT


def check(unit: ast.TranslationUnit, diags: Diagnostics, *, profile: str = "ps_2_0",
          entry: str = "main") -> ir.Module | None:
    """The checked module, or None if any error was reported (all of them are in `diags`)."""
    if profile not in PROFILES:
        diags.error("SZ0001", f"unknown profile '{profile}': use ps_2_0 or ps_3_0", None)
        return None
    return _check(unit, diags, profile, entry)


def _check(unit: ast.TranslationUnit, diags: Diagnostics, profile: str, entry: str) -> ir.Module | None:
    ctx = Ctx(diags, profile)
    module = ir.Module(profile=profile)
    bindings: dict[int, Span] = {}  # id(uniform) -> its `register(...)`, where a bad number is reported
    for item in unit.items:
        try:
            _top_level(ctx, module, item, bindings)
        except RecursionError:  # the parser's nesting limit should make this unreachable
            span = item.name_span if isinstance(item, ast.FunctionDecl) else item.span
            diags.error("SZ0002", "the shader nests expressions or statements too deeply to compile", span)
            return None
    main = find_entry(ctx, entry, unit.end)
    if main is not None:  # its uniform parameters take the registers after the globals'
        module.uniform_parameters = take_uniform_parameters(main)
        module.globals.extend(module.uniform_parameters)
        for var, binding in main.uniform_params:
            if binding is not None:
                _explicit_register(ctx, var, binding, bindings)
        check_entry(ctx, main)
        module.entry = main.function
        module.functions = _reachable(ctx, main)
    module.globals.extend(ctx.texture_samplers.values())  # the samplers `tex.Sample(s, uv)` reads through
    # After the reachable code is known: registers go to what it reads first, as fxc's.
    read = _Reads(module, {id(v) for v in module.globals} | set(ctx.sample_states))
    _judge_oversized(ctx, module, read)
    _drop_sample_only_states(ctx, module, read)
    _assign_registers(ctx, module.globals, read, bindings)
    return None if diags.has_errors else module


def _top_level(ctx: Ctx, module: ir.Module, item: ast.TopLevel, bindings: dict[int, Span]) -> None:
    if isinstance(item, ast.VarDecl):
        module.globals.extend(_global_decl(ctx, item, bindings))
    elif isinstance(item, ast.StructDecl):
        st = declare_struct(ctx, item)
        if item.variables is not None:
            module.globals.extend(_global_decl(ctx, item.variables, bindings, st))
    elif isinstance(item, ast.TypedefDecl):
        declare_typedef(ctx, item)
    elif isinstance(item, ast.FunctionDecl):
        _function(ctx, item)


class _Reads:
    """Whether the code reads a global (`id(v) in reads`): `_read_globals`, walked for at the first
    question. Only a shader past its register files, with an oversized uniform or with a
    SamplerState asks one; most never do, and the walk was a tenth of the checker's time. The
    globals are taken as they are now: the steps that ask drop some from the module."""

    __slots__ = ("functions", "globals", "wanted", "found")

    def __init__(self, module: ir.Module, wanted: set[int]) -> None:
        self.functions, self.globals, self.wanted = module.functions, list(module.globals), wanted
        self.found: set[int] | None = None

    def __contains__(self, key: int) -> bool:
        if self.found is None:
            self.found = _read_globals(self.functions, self.globals, self.wanted)
        return key in self.found


def _read_globals(functions: list[ir.Function], globals_: list[ir.Variable], wanted: set[int]) -> set[int]:
    """The ids of the globals (`wanted`: their ids) that the reachable code (`functions`) or a
    global initializer reads. The walk stops once every one is found: a shader without globals,
    or that reads all of them early, costs no walk of every expression."""
    found: set[int] = set()
    if not wanted:
        return found
    roots = [e for fn in functions for s in statements(fn.body) for e in expressions(s)]
    roots.reverse()  # popped in source order
    roots += [v.initializer for v in globals_ if v.initializer is not None]
    pop, extend = roots.pop, roots.extend
    while roots:
        e = pop()
        cls = type(e)
        if cls is ir.VarRef:
            key = id(e.var)
            if key in wanted:
                found.add(key)
                if len(found) == len(wanted):
                    break
        elif cls is not ir.Const:  # the leaves, about half of the nodes, have no operands to ask for
            extend(children(e))
    return found


def _drop_sample_only_states(ctx: Ctx, module: ir.Module, read: _Reads) -> None:
    """A SamplerState only ever passed to `tex.Sample` is sampler state, not a sampler of its
    own: fxc gives it no register (the texture's sampler takes it), so neither do we."""
    dropped = {k for k, v in ctx.sample_states.items() if k not in read and not v.register_explicit}
    if dropped:
        module.globals = [v for v in module.globals if id(v) not in dropped]


# --------------------------------------------------------------------------- globals
def _global_decl(ctx: Ctx, decl: ast.VarDecl, bindings: dict[int, Span], base: Type | None = None) -> list[ir.Variable]:
    if base is None:
        if decl.type.name == "string" and not decl.type.args:
            return []  # effect-file metadata (`string Description = "...";`): no value a shader can use
        base = resolve_type(ctx, decl.type)
    q = decl.qualifiers
    static, const = "static" in q, "const" in q
    out = []
    for d in decl.declarators:
        t = variable_type(ctx, base, d)
        init = None
        if d.initializer is not None and not isinstance(d.initializer, ast.StateBlock):
            init = check_initializer(ctx, d.initializer, t)
        if static:
            kind = ir.VarKind.CONST_GLOBAL if const and init is not None else ir.VarKind.STATIC_GLOBAL
            if const and init is None:
                ctx.diags.error("X3012", f"'{d.name}': missing initial value", d.name_span)
        else:
            kind = ir.VarKind.CONST_GLOBAL if const and init is not None else ir.VarKind.UNIFORM
        var = ir.Variable(d.name, t, kind, d.name_span, semantic=d.semantic.upper() if d.semantic else None,
                          initializer=init, is_const=const)
        if "row_major" in q:
            ctx.row_major.add(id(var))
        if kind is ir.VarKind.UNIFORM:
            _note_oversized(ctx, var, d)
        if d.register is not None and not is_error(var.type) and id(var) not in ctx.oversized:
            _explicit_register(ctx, var, d.register, bindings)
        prev = ctx.declare(var)
        if prev is not None:
            ctx.diags.error("X3003", f"redefinition of '{d.name}'", d.name_span, ("previous declaration", prev.span))
        out.append(var)
    return out


def register_class(t: Type, sm: int) -> str | None:
    """The register bank a uniform of type `t` lives in: 'c', 'i', 'b', 's', or None (texture)."""
    while isinstance(t, ArrayType):
        t = t.element
    if isinstance(t, SamplerType):
        return "s"
    if isinstance(t, TextureType) or is_error(t):
        return None
    if sm >= 3 and is_numeric(t) and not isinstance(t, MatrixType):
        if t.kind in (ScalarKind.INT, ScalarKind.UINT):
            return "i"
        if t.kind is ScalarKind.BOOL and isinstance(t, ScalarType):
            return "b"  # a b register holds one bool; bool vectors go to float registers
    return "c"


def register_count(t: Type, bank: str, row_major: bool = False) -> int:
    """How many consecutive registers of `bank` a uniform of type `t` takes."""
    if isinstance(t, ArrayType):
        return t.length * register_count(t.element, bank, row_major)
    if isinstance(t, StructType):
        return sum(register_count(f.type, bank, row_major) for f in t.fields)
    if isinstance(t, MatrixType) and bank == "c":
        return t.rows if row_major else t.cols  # column-major by default: one register per column
    return 1


def _note_oversized(ctx: Ctx, var: ir.Variable, d: ast.Declarator) -> None:
    """A uniform larger than its whole register file can never be bound (found in constant time:
    the count is arithmetic). The verdict waits for the code: fxc refuses it (X4507, at the array
    size that made it so large) when the entry point reads it, and drops it when nothing does (an
    effect file's vertex-shader matrices, say)."""
    bank = register_class(var.type, ctx.shader_model)
    if bank is None:
        return
    n = register_count(var.type, bank, id(var) in ctx.row_major)
    limit = _REGISTER_FILES[ctx.shader_model][bank]
    if n > limit:
        where = next((e.span for e in d.array_dims if e is not None), d.name_span)
        message = (f"maximum {ctx.profile} {_BANK_NAMES[bank]} register index ({limit}) exceeded: "
                   f"'{var.name}' needs {n} registers, the profile has {bank}0..{bank}{limit - 1}")
        ctx.oversized[id(var)] = (var, message, where)


def _judge_oversized(ctx: Ctx, module: ir.Module, read: _Reads) -> None:
    """X4507 for an oversized uniform the code reads; a warning, and no place among the module's
    globals (so no stage after this one sees its size), for one it does not."""
    for var, message, where in ctx.oversized.values():
        if id(var) in read:
            ctx.diags.error("X4507", message, where)
        else:
            ctx.diags.warning("SZ0102", message + "; nothing reads it, so it gets no register (fxc drops it)", where)
    module.globals[:] = [v for v in module.globals if id(v) not in ctx.oversized]


def _explicit_register(ctx: Ctx, var: ir.Variable, binding: ast.RegisterBinding, bindings: dict[int, Span]) -> None:
    if binding.profile is not None and not _profile_applies(binding.profile, ctx.profile):
        return
    text = binding.register.strip()
    bank, digits = text[:1].lower(), text[1:]
    if bank == "t" and digits.isdigit() and isinstance(var.type, TextureType):
        # D3D9 binds textures through their samplers: `tex.Sample(s, uv)` samples through s<N>
        ctx.texture_registers[id(var)] = int(digits)
        return
    if bank not in "cibs" or not digits.isdigit():
        ctx.diags.error("X3530", f"invalid register '{text}'", binding.span)
        return
    if var.kind is not ir.VarKind.UNIFORM:
        ctx.diags.error("X3530", f"'{var.name}': only uniform globals can be bound to registers", binding.span)
        return
    want = register_class(var.type, ctx.shader_model)
    if bank in "ib" and ctx.shader_model < 3:
        ctx.diags.error("X3530", f"register '{text}': {ctx.profile} has no {'integer' if bank == 'i' else 'bool'} "
                        "constant registers (they need ps_3_0)", binding.span)
        return
    ok = want == bank or (bank == "c" and want in ("i", "b"))
    if not ok:
        ctx.diags.error("X3530", f"'{var.name}': a {var.type} cannot be bound to register '{text}'"
                        + (f" (use {want}#)" if want else ""), binding.span)
        return
    # A number of ten digits or more is past every register file: kept as 10**9, never looped over.
    var.register = ir.Register(bank, int(digits) if len(digits) <= 9 else 10**9)
    var.register_explicit = True
    bindings[id(var)] = binding.span


def _profile_applies(written: str, profile: str) -> bool:
    w = written.lower()
    return w in ("ps", profile) or (w.startswith("ps_2") and profile.startswith("ps_2"))


def _assign_registers(ctx: Ctx, globals_: list[ir.Variable], read: _Reads, bindings: dict[int, Span]) -> None:
    """Explicit bindings reserve first (overlaps are errors); then the others take the lowest
    free run of registers in declaration order, as fxc does. One that no longer fits the register
    file is fxc's X4507 when the code reads it; an unread one gets no register (fxc drops it),
    with a warning."""
    used: dict[tuple[str, int], ir.Variable] = {}
    limits = _LIMITS[ctx.shader_model]
    uniforms = [v for v in globals_ if v.kind is ir.VarKind.UNIFORM and not is_error(v.type)]
    for v in uniforms:
        if v.register is None:
            continue
        bank = v.register.kind
        n = register_count(v.type, bank, id(v) in ctx.row_major)
        limit = _REGISTER_FILES[ctx.shader_model][bank]
        if v.register.index + n > limit:
            where = bindings.get(id(v), v.span)
            message = (f"maximum {ctx.profile} {_BANK_NAMES[bank]} register index ({limit}) exceeded: '{v.name}' on "
                       f"{where.text if where else v.register} does not fit {bank}0..{bank}{limit - 1}")
            if id(v) in read:
                ctx.diags.error("X4507", message, where)
            else:
                ctx.diags.warning("SZ0102", message + "; nothing reads it, so it gets no register", where)
            v.register = None
            continue
        for i in range(v.register.index, v.register.index + n):
            other = used.get((bank, i))
            if other is not None:
                ctx.diags.error("X4500", f"overlapping register semantics not yet implemented '{bank}{i}'", v.span,
                                (f"'{v.name}' and '{other.name}' both use register {bank}{i}; "
                                 f"'{other.name}' is declared here", other.span))
                break
            used[(bank, i)] = v
        _check_limit(ctx, v, bank, n, limits)
    auto = [v for v in uniforms if v.register is None and id(v) not in bindings
            and register_class(v.type, ctx.shader_model) is not None]
    placed, left = _first_fit(ctx, auto, dict(used))
    if any(id(v) in read for v in left):  # as fxc, which gives registers only to what the code reads
        placed, left = _first_fit(ctx, [v for v in auto if id(v) in read] + [v for v in auto if id(v) not in read], used)
    for v, start in placed:
        v.register = ir.Register(register_class(v.type, ctx.shader_model) or "c", start)
        v.register_explicit = False
        _check_limit(ctx, v, v.register.kind, register_count(v.type, v.register.kind, id(v) in ctx.row_major), limits)
    for v in left:
        bank = register_class(v.type, ctx.shader_model) or "c"
        limit = _REGISTER_FILES[ctx.shader_model][bank]
        message = f"maximum {ctx.profile} {_BANK_NAMES[bank]} register index ({limit}) exceeded by '{v.name}'"
        if id(v) in read:
            ctx.diags.error("X4507", message + " - try reducing the number of constants referenced", v.span)
        else:
            ctx.diags.warning("SZ0102", message + "; nothing reads it, so it gets no register", v.span)


def _first_fit(ctx: Ctx, order: list[ir.Variable], used: dict[tuple[str, int], ir.Variable]
               ) -> tuple[list[tuple[ir.Variable, int]], list[ir.Variable]]:
    """(variable, first register) for those that fit the register file in this order, and those left."""
    placed, left = [], []
    first_free: dict[str, int] = {}  # per bank, below it every register is taken: no rescans from 0
    for v in order:
        bank = register_class(v.type, ctx.shader_model) or "c"
        n = register_count(v.type, bank, id(v) in ctx.row_major)
        limit = _REGISTER_FILES[ctx.shader_model][bank]
        start = first_free.get(bank, 0)
        while (bank, start) in used:
            start += 1
        first_free[bank] = start
        while start + n <= limit and any((bank, i) in used for i in range(start, start + n)):
            start += 1
        if start + n > limit:
            left.append(v)
            continue
        for i in range(start, start + n):
            used[(bank, i)] = v
        placed.append((v, start))
    return placed, left


def _check_limit(ctx: Ctx, v: ir.Variable, bank: str, n: int, limits: dict[str, int]) -> None:
    assert v.register is not None
    limit = limits.get(bank)
    if limit is not None and v.register.index + n > limit:
        ctx.diags.warning("SZ0102", f"'{v.name}' uses register {bank}{v.register.index + n - 1}, beyond WPF's limit "
                          f"for {ctx.profile} ({bank}0..{bank}{limit - 1}): WPF will not load this shader", v.span)


# --------------------------------------------------------------------------- functions
def _function(ctx: Ctx, d: ast.FunctionDecl) -> None:
    ret = resolve_type(ctx, d.return_type)
    params: list[ir.Variable] = []
    defaults: list[ir.Expr | None] = []
    uniforms: list[tuple[ir.Variable, ast.RegisterBinding | None]] = []
    for p in d.params:
        t = resolve_type(ctx, p.type, p.array_dims)
        mods = p.modifiers
        direction = _INOUT if "inout" in mods or ("in" in mods and "out" in mods) else _OUT if "out" in mods else _IN
        if isinstance(t, VoidType):
            ctx.diags.error("SZ0203", f"'{p.name}': function parameters cannot be void", p.name_span)
            t = ERROR
        params.append(ir.Variable(p.name, t, _PARAM, p.name_span, direction,
                                  p.semantic.upper() if p.semantic else None, is_const="const" in mods))
        defaults.append(_default(ctx, p, t) if p.default is not None else None)
        if "uniform" in p.modifiers:
            uniforms.append((params[-1], p.register))
    info = _declare_function(ctx, d, ret, params, defaults)
    if info is None or d.body is None:
        return
    info.defined = True
    info.uniform_params = uniforms
    fn = info.function
    fn.params, fn.body, fn.span = params, None, d.name_span
    fn.return_semantic = d.return_semantic.upper() if d.return_semantic else None
    fn.is_inline = "inline" in d.modifiers
    ctx.current, ctx.loop_depth, ctx.switch_depth = info, 0, 0
    ctx.dynamic.clear()
    ctx.dynamic_pending.clear()
    ctx.uniform_read = False
    ctx.push()
    try:
        for p in params:
            prev = ctx.declare(p)
            if prev is not None:
                ctx.diags.error("X3003", f"redefinition of '{p.name}'", p.span)
        fn.body = check_block(ctx, d.body, scoped=False)
    finally:
        ctx.pop()
        ctx.current = None
    if not isinstance(ret, VoidType) and not is_error(ret) and not always_returns(fn.body):
        ctx.diags.error("X3507", f"'{d.name}': Not all control paths return a value", d.name_span)
    outs = [p for p in params if p.direction is _OUT and not is_error(p.type)]
    if outs:
        written = written_variables(fn.body)
        for p in outs:
            if id(p) not in written:
                ctx.diags.error("X3508", f"'{d.name}': output parameter '{p.name}' never assigned a value", p.span)


def _default(ctx: Ctx, p: ast.Param, t: Type) -> ir.Expr:
    assert p.default is not None
    x = check_expr(ctx, p.default)
    return x if is_error(x.type) else coerce(ctx, x, t)


def _declare_function(ctx: Ctx, d: ast.FunctionDecl, ret: Type, params: list[ir.Variable],
                      defaults: list[ir.Expr | None]) -> FunctionInfo | None:
    """The FunctionInfo for this declaration: an earlier prototype of the same signature, or new."""
    overloads = ctx.functions.setdefault(d.name, [])
    sig = tuple(map(type_of, params))
    # (a default, or an erroneous type: the tests in C, no generator per declaration)
    if defaults.count(None) != len(defaults) or ErrorType in map(type, sig):
        ctx.loose.add(d.name)
    info = ctx.signatures.get((d.name, sig))
    if info is not None:
        if info.function.return_type != ret:
            ctx.diags.error("X3003", f"'{d.name}': function return type differs from its earlier declaration",
                            d.name_span, ("earlier declaration", info.function.span))
            return None
        if d.body is not None and info.defined:
            ctx.diags.error("X3003", f"redefinition of '{d.name}'", d.name_span,
                            ("previous definition", info.function.span))
            return None
        if any(x is not None for x in defaults):
            info.defaults = defaults
        return info
    fn = ir.Function(d.name, params, ret, d.return_semantic.upper() if d.return_semantic else None, None, d.name_span)
    info = FunctionInfo(fn, defaults)
    overloads.append(info)
    ctx.signatures[(d.name, sig)] = info
    return info


def _reachable(ctx: Ctx, main: FunctionInfo) -> list[ir.Function]:
    """Functions the entry point (or a global initializer) uses, callees before callers; recursion is an
    error (X3500)."""
    order: list[ir.Function] = []
    state: dict[int, int] = {}  # 1: on the DFS stack, 2: done
    reported: set[int] = set()

    def visit(root: FunctionInfo) -> None:  # depth first, with a stack of its own: call chains may be long
        state[id(root)] = 1
        stack = [(root, iter(root.calls))]
        while stack:
            info, callees = stack[-1]
            callee = next(callees, None)
            if callee is not None:
                s = state.get(id(callee))
                if s == 1:
                    if id(callee) not in reported:
                        reported.add(id(callee))
                        ctx.diags.error("X3500", f"'{callee.function.name}': recursive functions not allowed",
                                        callee.function.span)
                elif s is None:
                    state[id(callee)] = 1
                    stack.append((callee, iter(callee.calls)))
                continue
            stack.pop()
            state[id(info)] = 2
            if info.codegen_errors:
                ctx.diags.extend(info.codegen_errors)
            if not info.defined:
                ctx.diags.error("SZ0303", f"'{info.function.name}': function is declared but never defined",
                                info.function.span)
            else:
                order.append(info.function)

    for info in ctx.global_calls:  # functions that global initializers call come first
        if state.get(id(info)) is None:
            visit(info)
    visit(main)
    return order


__all__ = ["PROFILES", "check", "register_class", "register_count"]
