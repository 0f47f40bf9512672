"""Walking the typed IR: what a statement holds (statements, expressions) and an expression's operands.

Every pass that looks through function bodies (loop bounds, static locals, generic sampler
dimensions, writes to a variable) walks with these, so a new IR node is taught to all of them here.
"""

from __future__ import annotations

from collections.abc import Iterator

from . import ir

# The fields that may hold an expression, on statements and on expressions (the rest hold other data).
_STMT_EXPR_FIELDS = ("expr", "condition", "init", "value", "selector")
_EXPR_FIELDS = ("base", "index", "operand", "left", "right", "condition", "if_true", "if_false", "target", "value")
_EXPR_LIST_FIELDS = ("args", "exprs")


def child_statements(s: ir.Stmt) -> list[ir.Stmt]:
    """The statements directly inside `s` (a block's body, both branches, a loop's init and body...)."""
    if isinstance(s, ir.Block):
        return list(s.body)
    if isinstance(s, ir.If):
        return [s.then] + ([s.otherwise] if s.otherwise else [])
    if isinstance(s, ir.For):
        return [*s.init, s.body]
    if isinstance(s, ir.While | ir.DoWhile):
        return [s.body]
    if isinstance(s, ir.Switch):
        return [x for c in s.cases for x in c.body]
    return []


def statements(s: ir.Stmt | None) -> Iterator[ir.Stmt]:
    """`s` and every statement nested in it, each before its children (source order)."""
    if s is None:
        return
    yield s
    for child in child_statements(s):
        yield from statements(child)


def expressions(s: ir.Stmt) -> list[ir.Expr]:
    """The expressions `s` itself holds (not those of its nested statements): a for loop's
    condition and steps, a declaration's initialiser, a return value, a switch selector..."""
    exprs = [getattr(s, name, None) for name in _STMT_EXPR_FIELDS]
    if isinstance(s, ir.For):
        exprs.extend(s.step)
    return [e for e in exprs if isinstance(e, ir.Expr)]


def children(e: ir.Expr) -> list[ir.Expr]:
    """The operands of `e`: its direct subexpressions, in field order."""
    out = []
    for name in _EXPR_FIELDS:
        child = getattr(e, name, None)
        if isinstance(child, ir.Expr):
            out.append(child)
    for name in _EXPR_LIST_FIELDS:
        out.extend(getattr(e, name, ()) or ())
    return out
