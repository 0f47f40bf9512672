"""Dead stores: assignments to locals whose values nothing reads, found by a backward liveness walk.

fxc drops dead code, and so must what we hand the GL driver: a fuzzed chain of 9,000 assignments
`v1 = v0 * 0.5; v2 = v1 * 0.5; ...` cut off by a `* 0` (fxc folds `x * 0` to 0; so do the D3D9
back end and the slot estimate) compiles to one instruction, yet as GLSL it took Mesa 17 s and
4.5 GB to compile. A product by a compile-time zero is zero here as there (`is_zero_product`),
so it reads neither operand.

The walk is conservative where it is cheap to be: only locals (`VarKind.LOCAL`) are judged, only
statements of a function's straight-line code are dropped (never inside a branch, a loop or a
switch), and a store whose value has side effects is kept.
"""

from __future__ import annotations

from . import ir
from .consteval import is_literal_zero
from .ir_walk import has_effects, nodes, root_variable


def is_zero_product(e: ir.Expr) -> bool:
    """`x * 0` (either side a compile-time zero, neither with side effects): fxc's value is 0."""
    if not (isinstance(e, ir.Binary) and e.op == "*"):
        return False
    if not (is_literal_zero(e.left) or is_literal_zero(e.right)):
        return False
    return not (has_effects(e.left) or has_effects(e.right))


def dead_stores(body: ir.Block) -> set[int]:
    """Ids of the `Declare`s (their initialisers) and assignment statements in `body` whose
    stored value no later code reads."""
    dead: set[int] = set()
    _statements(body.body, set(), dead)
    return dead


def _statements(stmts: list[ir.Stmt], live: set[int], dead: set[int]) -> None:
    """Walk `stmts` backwards; `live` (the ids of the locals read later) is updated in place, so
    the walk stays linear however many locals are live."""
    for s in reversed(stmts):
        t = type(s)
        if t is ir.Declare:
            _declare(s, live, dead)
        elif t is ir.ExprStmt and type(s.expr) is ir.Assign:
            _assign(s, live, dead)
        elif t is ir.Return:
            live.clear()  # nothing after a return runs
            if s.value is not None:
                live.update(_reads(s.value))
        elif t is ir.Block:
            _statements(s.body, live, dead)
        else:  # branches, loops, switches: kept whole, and whatever they read is live before them
            live.update(_reads(s))


def _declare(s: ir.Declare, live: set[int], dead: set[int]) -> None:
    var = s.var
    if var.kind is ir.VarKind.LOCAL:
        if s.init is not None and id(var) not in live and not has_effects(s.init):
            dead.add(id(s))
            return
        live.discard(id(var))
    if s.init is not None:
        live.update(_reads(s.init))


def _assign(s: ir.ExprStmt, live: set[int], dead: set[int]) -> None:
    target, value = s.expr.target, s.expr.value
    var = root_variable(target)
    if var is not None and var.kind is ir.VarKind.LOCAL:
        whole = type(target) is ir.VarRef
        if id(var) not in live and not has_effects(value) and (whole or not has_effects(target)):
            dead.add(id(s))
            return
        if whole:  # the old value is overwritten: live only through what the new one reads
            live.discard(id(var))
            live.update(_reads(value))
            return
    live.update(_reads(s.expr))  # a part written: the rest of the old value lives on


def _reads(code: ir.Stmt | ir.Expr) -> set[int]:
    """Ids of the locals `code` reads (a zero product reads neither side)."""
    return {id(x.var) for x in nodes(code, _is_zero_product_node)
            if type(x) is ir.VarRef and x.var.kind is ir.VarKind.LOCAL}


def _is_zero_product_node(x: object) -> bool:
    return type(x) is ir.Binary and x.op == "*" and is_zero_product(x)  # type: ignore[attr-defined]
