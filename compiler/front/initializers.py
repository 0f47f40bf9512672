"""Initializers: `{...}` lists flattened leaf by leaf against the declared type, as fxc does."""

from __future__ import annotations

from .. import ir
from ..diagnostics import Diagnostics
from ..types import (
    SCALARS,
    ArrayType,
    ScalarKind,
    StructType,
    Type,
    component_count,
    is_numeric,
)
from . import ast
from .check_expr import check_expr, coerce, kind_only
from .convert import components_of, convert, error_expr, is_error
from .scope import Ctx


def check_initializer(ctx: Ctx, init: ast.Expr, t: Type) -> ir.Expr:
    """An initializer for a variable of type `t`: an expression or a `{...}` list."""
    if isinstance(init, ast.InitList):
        items = flatten_init(ctx, init)
        if items is None or is_error(t):
            return error_expr(init.span)
        need = value_count(t)
        if need is None:
            ctx.diags.error("X3017", f"a '{t}' cannot be initialized with an initializer list", init.span)
            return error_expr(init.span)
        have = sum(value_count(x.type) or 0 for x in items)
        if have != need:
            ctx.diags.error("X3017", f"initializer does not match type: '{t}' needs {need} "
                            f"values, the list has {have}", init.span)
            return error_expr(init.span)
        queue = [(x, 0) for x in items]
        queue.reverse()
        return _build(ctx, t, queue, init.span)
    x = check_expr(ctx, init)
    if is_error(x.type) or is_error(t):
        return error_expr(init.span)
    if not is_numeric(t) and x.type != t and not (isinstance(t, StructType) and isinstance(x.type, StructType)):
        ctx.diags.error("X3017", f"cannot implicitly convert from '{x.type}' to '{t}'", x.span)
        return error_expr(init.span)
    return coerce(ctx, x, t)  # struct to struct: member by member where legacy HLSL allows it


def value_count(t: Type) -> int | None:
    """Scalar components of a type made only of numbers (arrays and structs of them), else None."""
    if is_numeric(t):
        return component_count(t)
    if isinstance(t, ArrayType):
        n = value_count(t.element)
        return None if n is None else n * t.length
    if isinstance(t, StructType):
        total = 0
        for f in t.fields:
            n = value_count(f.type)
            if n is None:
                return None
            total += n
        return total
    return None


def flatten_init(ctx: Ctx, init: ast.InitList) -> list[ir.Expr] | None:
    out: list[ir.Expr] = []
    failed = False
    for item in init.items:
        if isinstance(item, ast.InitList):
            sub = flatten_init(ctx, item)
            failed = failed or sub is None
            out.extend(sub or [])
            continue
        x = check_expr(ctx, item)
        if is_error(x.type):
            failed = True
        elif value_count(x.type) is None:
            ctx.diags.error("X3017", f"'{x.type}' cannot appear in an initializer list", x.span)
            failed = True
        out.append(x)
    return None if failed else out


def _build(ctx: Ctx, t: Type, queue: list[tuple[ir.Expr, int]], span: object) -> ir.Expr:
    """Takes `t`'s components from the (reversed) queue of items, leaves in row-major order."""
    head, off = queue[-1]
    if off == 0 and head.type == t:
        queue.pop()
        return head
    if isinstance(t, ArrayType):
        return ir.Construct(t, span, [_build(ctx, t.element, queue, span) for _ in range(t.length)])
    if isinstance(t, StructType):
        return ir.Construct(t, span, [_build(ctx, f.type, queue, span) for f in t.fields])
    need = component_count(t)
    args: list[ir.Expr] = []
    while need:
        head, off = queue.pop()
        ht = head.type
        if isinstance(ht, ArrayType):  # open the aggregate: its elements join the queue
            queue.extend((ir.Index(ht.element, head.span, head, ir.Const(SCALARS[ScalarKind.INT], None, (i,))), 0)
                         for i in reversed(range(ht.length)))
            continue
        if isinstance(ht, StructType):
            queue.extend((ir.Member(f.type, head.span, head, f.name), 0) for f in reversed(ht.fields))
            continue
        n = component_count(ht)
        take = min(n - off, need)
        if off == 0 and take == n:
            args.append(head)
        else:
            args.append(components_of(head, off, take))
            if off + take < n:
                queue.append((head, off + take))
        need -= take
    if len(args) == 1 and component_count(args[0].type) == component_count(t):
        out = convert(args[0], t, ctx.diags, explicit=True)
        if out is not None:
            return out
    return ir.Construct(t, span, [kind_only(a, t.kind) for a in args])


def init_list_length(ctx: Ctx, init: ast.Expr, element: Type) -> int | None:
    """How many elements an unsized array `a[] = {...}` gets from its initializer list."""
    if not isinstance(init, ast.InitList):
        return None
    # the same names, types and functions, its own diagnostics; no current function: the calls and
    # the errors fxc reports only for compiled code are the real check's to record, not this count's
    quiet = Ctx(Diagnostics(), ctx.profile, names=ctx.names, scopes=ctx.scopes, types=ctx.types,
                functions=ctx.functions, signatures=ctx.signatures, loose=ctx.loose)
    items = flatten_init(quiet, init)
    per = value_count(element) or 0
    if items is None or per == 0:
        return None
    total = sum(value_count(x.type) or 0 for x in items)
    return max(1, -(-total // per))
