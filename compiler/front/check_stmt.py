"""Statements and local declarations: AST to IR, plus the control-flow rules HLSL enforces."""

from __future__ import annotations

from .. import consteval, ir
from ..source import Span
from ..types import (
    SCALARS,
    ArrayType,
    SamplerType,
    ScalarKind,
    StructField,
    StructType,
    Type,
    VoidType,
    is_numeric,
)
from . import ast
from .check_expr import (
    EXPRESSIONS,
    check_expr,
    coerce,
    const_int,
    resolve_type,
)
from .convert import ERROR, cast_scalar, error_expr, is_error, is_scalar_like
from .dynamic import dynamic_source, note_declaration
from .initializers import check_initializer, init_list_length
from .scope import Ctx
from .typenames import with_dims

# the checker's one instance of each (SCALARS): a condition of that type is coerced by identity
_BOOL = SCALARS[ScalarKind.BOOL]
_INT = SCALARS[ScalarKind.INT]
_LOCAL, _STATIC_LOCAL = ir.VarKind.LOCAL, ir.VarKind.STATIC_LOCAL  # (an enum class lookup costs a call)


# --------------------------------------------------------------------------- type declarations
def declare_struct(ctx: Ctx, d: ast.StructDecl) -> Type:
    fields: list[StructField] = []
    seen: set[str] = set()
    for f in d.fields:
        t = resolve_type(ctx, f.type, f.array_dims)
        if f.name in seen:
            ctx.diags.error("X3003", f"redefinition of '{f.name}'", f.span)
            continue
        seen.add(f.name)
        if isinstance(t, VoidType):
            ctx.diags.error("SZ0203", f"'{f.name}': struct members cannot be void", f.span)
            t = ERROR
        fields.append(StructField(f.name, t, f.semantic.upper() if f.semantic else None))
    st = StructType(d.name or f"<anonymous struct at line {d.span.line}>", tuple(fields))
    for f in d.fields:
        ctx.field_spans.setdefault((st.name, f.name), f.span)
    if d.name:
        if d.name in ctx.types:
            ctx.diags.error("X3003", f"redefinition of '{d.name}'", d.span)
        ctx.types[d.name] = st
    return st


def declare_typedef(ctx: Ctx, d: ast.TypedefDecl) -> None:
    base = declare_struct(ctx, d.type) if isinstance(d.type, ast.StructDecl) else resolve_type(ctx, d.type)
    for name, dims, span in d.names:
        t = resolve_type_dims(ctx, base, dims, where=span)
        if name in ctx.types and ctx.types[name] != t:
            ctx.diags.error("X3003", f"redefinition of '{name}'", span)
        ctx.types[name] = t


def resolve_type_dims(ctx: Ctx, base: Type, dims: list[ast.Expr | None], unsized: int | None = None,
                      where: Span | None = None) -> Type:
    return with_dims(ctx, base, dims, const_int, unsized, where) if dims else base


def declarator_type(ctx: Ctx, base: Type, d: ast.Declarator) -> Type:
    """A declarator's full type; `a[] = {...}` takes its length from the initializer list."""
    unsized = None
    if d.array_dims and d.array_dims[0] is None and d.initializer is not None:
        elem = resolve_type_dims(ctx, base, d.array_dims[1:], where=d.name_span)
        unsized = init_list_length(ctx, d.initializer, elem)
    if d.array_dims and d.array_dims[0] is None and unsized is None:
        ctx.diags.error("X3074", f"'{d.name}': implicit array missing initial value", d.name_span)
        return ERROR
    return resolve_type_dims(ctx, base, d.array_dims, unsized, d.name_span)


def variable_type(ctx: Ctx, base: Type, d: ast.Declarator) -> Type:
    """The type a declared variable (global or local) gets: ERROR after an error in its base type
    or its declarator, or for `void` (SZ0203)."""
    if is_error(base):
        return ERROR
    t = declarator_type(ctx, base, d)
    if isinstance(t, VoidType):
        ctx.diags.error("SZ0203", f"'{d.name}': variables cannot be void", d.name_span)
        return ERROR
    return t


# --------------------------------------------------------------------------- locals
def _local_decl(ctx: Ctx, decl: ast.VarDecl, base: Type | None = None) -> list[ir.Stmt]:
    if base is None:
        base = resolve_type(ctx, decl.type)
    static = "static" in decl.qualifiers
    const = "const" in decl.qualifiers
    out: list[ir.Stmt] = []
    for d in decl.declarators:
        t = variable_type(ctx, base, d)
        init = None
        if d.initializer is not None:
            init = check_initializer(ctx, d.initializer, t)
        elif const:
            ctx.diags.error("X3012", f"'{d.name}': missing initial value", d.name_span)
        var = ir.Variable(d.name, t, _STATIC_LOCAL if static else _LOCAL, d.name_span,
                          semantic=d.semantic.upper() if d.semantic else None, is_const=const)
        if const and init is not None and not is_error(init.type):
            var.initializer = init  # lets consteval fold `const int N = 4; float w[N];`
        if init is not None:  # (a declaration without a value assigns nothing)
            note_declaration(ctx, var, init)
        prev = ctx.declare(var)
        if prev is not None:
            ctx.diags.error("X3003", f"redefinition of '{d.name}'", d.name_span, ("previous declaration", prev.span))
        out.append(ir.Declare(d.span, var, init))
    return out


def _decl_stmt(ctx: Ctx, s: ast.DeclStmt) -> list[ir.Stmt]:
    d = s.decl
    if isinstance(d, ast.VarDecl):
        return _local_decl(ctx, d)
    if isinstance(d, ast.StructDecl):
        st = declare_struct(ctx, d)
        return _local_decl(ctx, d.variables, st) if d.variables is not None else []
    declare_typedef(ctx, d)
    return []


# --------------------------------------------------------------------------- statements
# what ends a block inside a loop or switch, and elsewhere (sets of classes: the statement classes
# have no subclasses, and a block is searched for them by C-level scans of its statements' classes)
_LEAVES = frozenset((ir.Return, ir.Break, ir.Continue))
_RETURN = frozenset((ir.Return,))
_FOR_OR_WHILE = (ir.For, ir.While)


def check_block(ctx: Ctx, b: ast.Block, scoped: bool = True) -> ir.Block:
    if scoped:
        ctx.push()
    try:
        body: list[ir.Stmt] = []
        table = _STMTS  # `check_stmt`'s table, called directly: a frame less per statement
        for s in b.body:
            body.extend(table[type(s)](ctx, s))
        # Statements after a return, break or continue of the same block never run: checked (their
        # errors are errors, as in fxc) but not kept, so no back end emits them (fifty thousand
        # `return`s in a row crashed the GL driver's compiler).
        leaves = _LEAVES if ctx.loop_depth or ctx.switch_depth else _RETURN  # a stray break: X3000 of its own
        kinds = list(map(type, body))
        if leaves.isdisjoint(kinds):
            return ir.Block(b.span, body)
        end = min([kinds.index(k) for k in leaves if k in kinds])
        return ir.Block(b.span, body if end + 1 == len(body) else body[:end + 1])
    finally:
        if scoped:
            ctx.pop()


def check_stmt(ctx: Ctx, s: ast.Stmt) -> list[ir.Stmt]:
    return _STMTS[type(s)](ctx, s)


def _sub(ctx: Ctx, s: ast.Stmt) -> ir.Stmt:
    """A nested statement (if/loop body): its own scope, one IR statement."""
    if isinstance(s, ast.Block):
        return check_block(ctx, s)
    ctx.push()
    try:
        body = _STMTS[type(s)](ctx, s)
    finally:
        ctx.pop()
    return body[0] if len(body) == 1 else ir.Block(s.span, body)


def condition(ctx: Ctx, e: ast.Expr, what: str) -> ir.Expr:
    x = check_expr(ctx, e)
    if is_error(x.type):
        return x
    if not is_numeric(x.type) or not is_scalar_like(x.type):
        ctx.diags.error("X3019", f"{what} conditional expressions must evaluate to a scalar", x.span)
        return error_expr(x.span)
    return coerce(ctx, x, _BOOL)


def _attributes(ctx: Ctx, attrs: list[ast.Attribute]) -> tuple[tuple[str, ...], int | None]:
    if not attrs:
        return (), None  # most statements have none: no list built per if and loop
    names = []
    count = None
    for a in attrs:
        names.append(a.name.lower())
        if a.name.lower() == "unroll" and a.args:
            count = const_int(ctx, a.args[0])
    return tuple(names), count


def _expr_stmt(ctx: Ctx, s: ast.ExprStmt) -> list[ir.Stmt]:
    e = s.expr
    return [ir.ExprStmt(s.span, EXPRESSIONS[type(e)](ctx, e))]  # (check_expr's table: a frame less per statement)


def _if(ctx: Ctx, s: ast.If) -> list[ir.Stmt]:
    cond = condition(ctx, s.condition, "if statement")
    then = _sub(ctx, s.then)
    otherwise = _sub(ctx, s.otherwise) if s.otherwise is not None else None
    attrs, _ = _attributes(ctx, s.attributes)
    return [ir.If(s.span, cond, then, otherwise, attrs)]


def _loop_body(ctx: Ctx, body: ast.Stmt) -> ir.Stmt:
    ctx.loop_depth += 1
    try:
        return _sub(ctx, body)
    finally:
        ctx.loop_depth -= 1


def _static_loop_check(ctx: Ctx, cond: ir.Expr | None, attrs: tuple[str, ...], span: object) -> None:
    """ps_2_x has no dynamic flow control: fxc must unroll every loop, which it cannot do when
    the condition depends on a value only known at run time (a uniform)."""
    if ctx.shader_model >= 3 or cond is None:
        return
    source = dynamic_source(ctx, cond)
    if source is not None:
        ctx.codegen_error("X3511", "unable to unroll loop, loop does not appear to terminate in a timely manner "
                          f"(its condition depends on {source}, known only at run time; {ctx.profile} has no "
                          "dynamic loops: use ps_3_0)", cond.span)
    elif "loop" in attrs:
        ctx.codegen_error("X3531", f"can't unroll loops marked with loop attribute: [loop] asks for a dynamic loop, "
                          f"which {ctx.profile} does not have (remove [loop], or use ps_3_0)", span)


def _for(ctx: Ctx, s: ast.For) -> list[ir.Stmt]:
    ctx.push()
    try:
        init = check_stmt(ctx, s.init) if s.init is not None else []
        cond = condition(ctx, s.condition, "for statement") if s.condition is not None else None
        step = [check_expr(ctx, s.step)] if s.step is not None else []
        attrs, count = _attributes(ctx, s.attributes)
        _static_loop_check(ctx, cond, attrs, s.span)
        body = _loop_body(ctx, s.body)
    finally:
        ctx.pop()
    return [ir.For(s.span, init, cond, step, body, attrs, count)]


def _while(ctx: Ctx, s: ast.While) -> list[ir.Stmt]:
    cond = condition(ctx, s.condition, "while statement")
    attrs, _ = _attributes(ctx, s.attributes)
    _static_loop_check(ctx, cond, attrs, s.span)
    return [ir.While(s.span, cond, _loop_body(ctx, s.body), attrs)]


def _do(ctx: Ctx, s: ast.DoWhile) -> list[ir.Stmt]:
    body = _loop_body(ctx, s.body)
    cond = condition(ctx, s.condition, "do-while statement")
    attrs, _ = _attributes(ctx, s.attributes)
    _static_loop_check(ctx, cond, attrs, s.span)
    return [ir.DoWhile(s.span, body, cond, attrs)]


def _switch(ctx: Ctx, s: ast.Switch) -> list[ir.Stmt]:
    sel = check_expr(ctx, s.selector)
    if not is_error(sel.type):
        if not is_numeric(sel.type) or not is_scalar_like(sel.type):
            ctx.diags.error("X3019", "switch statement conditional expressions must evaluate to a scalar", sel.span)
            sel = error_expr(sel.span)
        else:
            sel = coerce(ctx, sel, _INT)
    cases: list[ir.SwitchCase] = []
    seen: set[int | None] = set()
    ctx.switch_depth += 1
    ctx.push()
    try:
        for c in s.cases:
            labels: list[int | None] = []
            for label in c.labels:
                v = None if label is None else const_int(ctx, label)
                if label is not None and v is None:
                    ctx.diags.error("X3020", "case labels must be integer constants", label.span)
                    continue
                if v is not None:  # compared with the int selector: the label is an int too (`case 3e38:` wraps)
                    v = cast_scalar(v, ScalarKind.INT)
                if v in seen:
                    ctx.diags.error("X3066", "duplicate case label" if v is not None else "duplicate default label",
                                    label.span if label is not None else c.span)
                seen.add(v)
                labels.append(v)
            body: list[ir.Stmt] = []
            for st in c.body:
                body.extend(check_stmt(ctx, st))
            cases.append(ir.SwitchCase(labels, body, c.span))
    finally:
        ctx.pop()
        ctx.switch_depth -= 1
    attrs, _ = _attributes(ctx, s.attributes)
    return [ir.Switch(s.span, sel, cases, attrs)]


def _break(ctx: Ctx, s: ast.Break) -> list[ir.Stmt]:
    if ctx.loop_depth == 0 and ctx.switch_depth == 0:
        ctx.diags.error("X3000", "'break' is only allowed inside a loop or a switch", s.span)
    return [ir.Break(s.span)]


def _continue(ctx: Ctx, s: ast.Continue) -> list[ir.Stmt]:
    if ctx.loop_depth == 0:
        ctx.diags.error("X3000", "'continue' is only allowed inside a loop", s.span)
    return [ir.Continue(s.span)]


def _return(ctx: Ctx, s: ast.Return) -> list[ir.Stmt]:
    assert ctx.current is not None
    fn = ctx.current.function
    if s.value is None:
        if not isinstance(fn.return_type, VoidType) and not is_error(fn.return_type):
            ctx.diags.error("X3080", f"'{fn.name}': function must return a value", s.span)
        return [ir.Return(s.span, None)]
    x = check_expr(ctx, s.value)
    if isinstance(fn.return_type, VoidType):
        if not is_error(x.type):
            ctx.diags.error("X3079", f"'{fn.name}': void functions cannot return a value", s.value.span)
        return [ir.Return(s.span, None)]
    rt = fn.return_type
    if (not is_numeric(rt) and not is_error(x.type) and x.type != rt
            and not (isinstance(x.type, StructType) and isinstance(rt, StructType))):  # (struct to struct: coerce decides)
        ctx.diags.error("X3017", f"cannot implicitly convert from '{x.type}' to '{fn.return_type}'", x.span)
        return [ir.Return(s.span, error_expr(x.span))]
    return [ir.Return(s.span, coerce(ctx, x, fn.return_type))]


def _discard(ctx: Ctx, s: ast.Discard) -> list[ir.Stmt]:
    return [ir.Discard(s.span)]


def _block(ctx: Ctx, s: ast.Block) -> list[ir.Stmt]:
    return [check_block(ctx, s)]


def _empty(ctx: Ctx, s: ast.Empty) -> list[ir.Stmt]:
    return []


class _Statements(dict):
    """Class of AST statement -> its checker; a class without one gives no statement (`__missing__`)."""

    def __missing__(self, key: type) -> object:
        return _empty


_STMTS = _Statements({
    ast.Block: _block,
    ast.DeclStmt: _decl_stmt,
    ast.ExprStmt: _expr_stmt,
    ast.Empty: _empty,
    ast.If: _if,
    ast.For: _for,
    ast.While: _while,
    ast.DoWhile: _do,
    ast.Switch: _switch,
    ast.Break: _break,
    ast.Continue: _continue,
    ast.Return: _return,
    ast.Discard: _discard,
})


# --------------------------------------------------------------------------- control paths
def always_returns(s: ir.Stmt) -> bool:
    """Does every path through `s` end in `return`?

    `discard` does not end a path for fxc (X3507 all the same): D3D's discard only marks the
    pixel, which runs on to its return (and keeps feeding its quad's derivatives)."""
    if isinstance(s, ir.Return):
        return True
    if isinstance(s, ir.Block):
        # from the end: a function's return is its last statement (the answer is the same in any
        # order; front to back asked every loop of a long function whether it never ends)
        body = s.body
        if body and type(body[-1]) is ir.Return:  # the commonest answer, without a generator
            return True
        return any(always_returns(x) for x in reversed(body))
    if isinstance(s, ir.If):
        return s.otherwise is not None and always_returns(s.then) and always_returns(s.otherwise)
    if isinstance(s, ir.Switch):
        has_default = any(None in c.labels for c in s.cases)
        bodies = [c.body for c in s.cases if c.body]
        return has_default and bool(bodies) and all(
            any(always_returns(x) for x in b) and not any(isinstance(x, ir.Break) for x in b) for b in bodies)
    if isinstance(s, _FOR_OR_WHILE):  # a loop that never ends unless it returns
        return _always_true(s.condition) and not _breaks(s.body)
    if isinstance(s, ir.DoWhile):
        return always_returns(s.body) or (_always_true(s.condition) and not _breaks(s.body))
    return False


def _always_true(cond: ir.Expr | None) -> bool:
    if cond is None:
        return True
    value = consteval.fold(cond)
    return value is not None and all(bool(v) for v in value)


def _breaks(s: ir.Stmt) -> bool:
    if isinstance(s, ir.Break):
        return True
    if isinstance(s, ir.Block):
        return any(_breaks(x) for x in s.body)
    if isinstance(s, ir.If):
        return _breaks(s.then) or (s.otherwise is not None and _breaks(s.otherwise))
    return False


def is_object(t: Type) -> bool:
    """Samplers (and arrays of them): no value, only usable as arguments to texture functions."""
    return isinstance(t, SamplerType) or (isinstance(t, ArrayType) and is_object(t.element))


__all__ = ["always_returns", "check_block", "declarator_type", "declare_struct", "declare_typedef", "is_object",
           "variable_type"]
