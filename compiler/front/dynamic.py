"""Loops bounded by a uniform: the ps_2_x mistake the checker reports itself.

ps_2_0 has no dynamic flow control, so fxc unrolls every loop; it cannot when the loop's
condition depends on a uniform (an effect property), directly or through a local variable that
was assigned from one. The checker records such locals as it goes (`note_assignment`) and asks
`dynamic_source` about loop conditions. The general rule (a loop without a static trip count,
say one bounded by a pixel input) is `compiler.loops.check_loops`, which works on the finished
IR; this early check names the uniform, which is what the user has to change.
"""

from __future__ import annotations

from .. import ir
from ..ir_walk import LVALUE_PARTS, children
from .scope import Ctx


def dynamic_source(ctx: Ctx, e: ir.Expr) -> str | None:
    """What makes `e` an effect-property value ("the uniform 'n'"), or None."""
    if not ctx.uniform_read:  # no uniform read in this function yet: nothing in it can depend on one
        ctx.dynamic_pending.clear()
        return None
    _settle(ctx)
    return _source(ctx, e)


def _source(ctx: Ctx, e: ir.Expr) -> str | None:
    stack = [e]  # a loop, not recursion: long generated expressions are fine
    while stack:
        x = stack.pop()
        if isinstance(x, ir.VarRef):
            v = x.var
            if v.kind is ir.VarKind.UNIFORM:
                return f"the uniform '{v.name}'"
            found = ctx.dynamic.get(id(v))
            if found is not None:
                return found
            continue
        stack.extend(children(x))  # the operand fields of its class only, not every field
    return None


_LOCALS = (ir.VarKind.LOCAL, ir.VarKind.STATIC_LOCAL)


def note_assignment(ctx: Ctx, target: ir.Expr, value: ir.Expr | None) -> None:
    """After `target = value` (or a declaration), remember a local that may now hold a uniform's value.

    Only recorded here: the values are walked when a loop condition asks (`_settle`), in the
    order they were assigned, which gives the same answer as walking each at once, and code
    without loops (most of it, and all of a long generated function) never pays for the walk."""
    if ctx.shader_model >= 3 or value is None:
        return
    while isinstance(target, LVALUE_PARTS):
        target = target.base
    if isinstance(target, ir.VarRef) and target.var.kind in _LOCALS:
        ctx.dynamic_pending.append((target.var, value))


def note_declaration(ctx: Ctx, var: ir.Variable, value: ir.Expr) -> None:
    """`note_assignment` of a declared variable's initial value (no reference made to be unwrapped)."""
    if ctx.shader_model < 3 and var.kind in _LOCALS:
        ctx.dynamic_pending.append((var, value))


def _settle(ctx: Ctx) -> None:
    """Walk the assignments recorded since the last loop condition, in order."""
    for var, value in ctx.dynamic_pending:
        if id(var) in ctx.dynamic:
            continue
        source = _source(ctx, value)
        if source is not None:
            ctx.dynamic[id(var)] = f"'{var.name}' (set from {source})"
    ctx.dynamic_pending.clear()
