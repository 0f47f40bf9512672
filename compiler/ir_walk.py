"""Walking the typed IR: what a statement holds (statements, expressions), an expression's
operands, and the variables code may write.

Every pass that looks through function bodies (loop bounds, static locals, generic sampler
dimensions, writes to a variable) walks with these, so a new IR node is taught to all of them here.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Iterator

from . import ir

# Classes that isinstance tests ask about often, as tuples built once: an `A | B` union written in
# the call is built anew each time, which was most of the cost of a cheap test on every statement.
LOOPS = (ir.For, ir.While, ir.DoWhile)
LVALUE_PARTS = (ir.Swizzle, ir.MatrixElements, ir.Index, ir.Member)  # around an l-value's variable
_IN = ir.Direction.IN  # a module name: an enum member looked up on its class costs a call

# The fields that may hold an expression, on statements and on expressions (the rest hold other data).
_STMT_EXPR_FIELDS = ("expr", "condition", "init", "value", "selector")
_EXPR_FIELDS = ("base", "index", "operand", "left", "right", "condition", "if_true", "if_false", "target", "value")
_EXPR_LIST_FIELDS = ("args", "exprs")


def child_statements(s: ir.Stmt) -> list[ir.Stmt]:
    """The statements directly inside `s` (a block's body, both branches, a loop's init and body...)."""
    inside = _CHILD_STATEMENTS.get(type(s))
    return [] if inside is None else inside(s)


# What each compound statement holds, by its class: found by one lookup (every walk of statements
# asks it of every statement, most of which are leaves that hold none).
_CHILD_STATEMENTS: dict[type, Callable[..., list[ir.Stmt]]] = {
    ir.Block: lambda s: list(s.body),
    ir.If: lambda s: [s.then] + ([s.otherwise] if s.otherwise else []),
    ir.For: lambda s: [*s.init, s.body],
    ir.While: lambda s: [s.body],
    ir.DoWhile: lambda s: [s.body],
    ir.Switch: lambda s: [x for c in s.cases for x in c.body],
}


def statements(s: ir.Stmt | None) -> Iterator[ir.Stmt]:
    """`s` and every statement nested in it, each before its children (source order)."""
    if s is None:
        return
    stack = [s]  # a stack, not nested generators: each level of those costs every statement below it
    pop, extend, inside_of = stack.pop, stack.extend, _CHILD_STATEMENTS.get
    while stack:
        x = pop()
        yield x
        inside = inside_of(type(x))
        if inside is not None:
            extend(reversed(inside(x)))


def expressions(s: ir.Stmt) -> list[ir.Expr]:
    """The expressions `s` itself holds (not those of its nested statements): a for loop's
    condition and steps, a declaration's initialiser, a return value, a switch selector..."""
    exprs = [getattr(s, name, None) for name in _STMT_EXPR_FIELDS]
    if isinstance(s, ir.For):
        exprs.extend(s.step)
    return [e for e in exprs if isinstance(e, ir.Expr)]


def children(e: ir.Expr) -> list[ir.Expr]:
    """The operands of `e`: its direct subexpressions, in field order."""
    single, lists = _operand_fields(type(e))
    out = []
    for name in single:
        child = getattr(e, name)
        if isinstance(child, ir.Expr):
            out.append(child)
    for name in lists:
        out.extend(getattr(e, name) or ())
    return out


@functools.cache
def _operand_fields(cls: type) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Which of the operand fields a class of expression has (asked once per class: the walk
    runs once per node of every pass, and most nodes have one or two of the ten names)."""
    names = {f.name for f in dataclasses.fields(cls)} if dataclasses.is_dataclass(cls) else set(dir(cls))
    return tuple(n for n in _EXPR_FIELDS if n in names), tuple(n for n in _EXPR_LIST_FIELDS if n in names)


def nodes(code: ir.Stmt | ir.Expr, prune: Callable[[object], bool] | None = None) -> Iterator[object]:
    """`code` and every statement, switch case and expression inside it, in no promised order
    (for questions about the whole: does it call, write, discard...); `prune(x)`: x is yielded
    but nothing inside it."""
    stack: list[object] = [code]
    pop, push, extend = stack.pop, stack.append, stack.extend
    while stack:
        x = pop()
        yield x
        if prune is not None and prune(x):
            continue
        single, lists = _node_fields(type(x))
        for name in single:
            child = getattr(x, name)
            if child is not None:
                push(child)
        for name in lists:
            extend(getattr(x, name) or ())


def node_list(code: ir.Stmt | ir.Expr) -> list[object]:
    """What `nodes(code)` yields, in the same order, as a list built in one loop: a generator's
    resumption per node was most of the cost of the walks that count over megabyte expressions."""
    out: list[object] = []
    stack: list[object] = [code]
    pop, push, extend, keep, fields = stack.pop, stack.append, stack.extend, out.append, _node_fields
    while stack:
        x = pop()
        keep(x)
        t = type(x)
        if t in _LEAVES:
            continue  # the commonest nodes hold nothing
        if t is ir.Binary:  # the commonest inner node: its operands as `_node_fields` orders them
            push(x.left)
            push(x.right)
            continue
        single, lists = fields(t)
        for name in single:
            child = getattr(x, name)
            if child is not None:
                push(child)
        for name in lists:
            extend(getattr(x, name) or ())
    return out


def root_variable(target: ir.Expr) -> ir.Variable | None:
    """The variable an l-value writes into, through swizzles, indexing and members (None: not one)."""
    while isinstance(target, LVALUE_PARTS):
        target = target.base
    return target.var if isinstance(target, ir.VarRef) else None


def written_variables(code: ir.Stmt | ir.Expr) -> set[int]:
    """Ids of the variables a statement or expression may write: assignment targets and out
    arguments (of user functions and intrinsics), anywhere inside it."""
    found: set[int] = set()
    # the walk of `nodes`, written out: the loop search asks this of every statement of a
    # function, and a generator's resumption per node was a fifth of its cost. Leaves (variables
    # and literals, half of all nodes) are never pushed: they write nothing and hold nothing.
    t = type(code)
    if t is ir.ExprStmt or t is ir.Declare:  # a statement of one expression: that expression's writes
        code = code.expr if t is ir.ExprStmt else code.init
        if code is None:
            return found
        t = type(code)
    if t in _LEAVES or (t is ir.Binary and type(code.left) in _LEAVES and type(code.right) in _LEAVES):
        return found  # (`i < n`: most loop conditions, no stack for them)
    stack: list[object] = [code]
    pop, push, extend, fields, leaves = stack.pop, stack.append, stack.extend, _node_fields, _LEAVES
    while stack:
        x = pop()
        t = type(x)
        if t is ir.Binary:
            if type(x.left) not in leaves:
                push(x.left)
            if type(x.right) not in leaves:
                push(x.right)
            continue
        if t is ir.Swizzle:  # the commonest node of one operand (`uv.y`): its base without the field table
            if type(x.base) not in leaves:
                push(x.base)
            continue
        if t is ir.Assign:
            target = x.target
            if type(target) is ir.VarRef:  # the commonest target: its variable without a walk
                found.add(id(target.var))
            else:
                _add_root(target, found)
        elif t is ir.Call:
            for a, p in zip(x.args, x.function.params, strict=False):
                if p.direction is not _IN:
                    _add_root(a, found)
        elif t is ir.IntrinsicCall:
            for i in x.out_args:
                _add_root(x.args[i], found)
        single, lists = fields(t)
        for name in single:
            child = getattr(x, name)
            if child is not None and type(child) not in leaves:
                push(child)
        for name in lists:
            extend(getattr(x, name) or ())
    return found


_LEAVES = frozenset((ir.VarRef, ir.Const))


def _add_root(target: ir.Expr, found: set[int]) -> None:
    var = root_variable(target)
    if var is not None:
        found.add(id(var))


# What each statement holds: (fields of one statement or expression, fields of a list of them).
# Switch cases are walked as nodes of their own (their bodies are lists of statements).
_STMT_FIELDS: dict[type, tuple[tuple[str, ...], tuple[str, ...]]] = {
    ir.Block: ((), ("body",)),
    ir.Declare: (("init",), ()),
    ir.ExprStmt: (("expr",), ()),
    ir.If: (("condition", "then", "otherwise"), ()),
    ir.For: (("condition", "body"), ("init", "step")),
    ir.While: (("condition", "body"), ()),
    ir.DoWhile: (("body", "condition"), ()),
    ir.Switch: (("selector",), ("cases",)),
    ir.SwitchCase: ((), ("body",)),
    ir.Return: (("value",), ()),
}


@functools.cache
def _node_fields(cls: type) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The fields of a class of statement or expression that hold further statements or expressions."""
    if issubclass(cls, ir.Const):
        return (), ()  # a leaf: its `value` is numbers
    if issubclass(cls, ir.Expr):
        return _operand_fields(cls)
    return _STMT_FIELDS.get(cls, ((), ()))


_EFFECT_NODES = (ir.Assign, ir.Call)
_EFFECT_INTRINSICS = {"clip", "sincos", "modf", "frexp"}


def has_effects(e: ir.Expr) -> bool:
    """Whether evaluating `e` writes anything (or may discard the pixel)."""
    if isinstance(e, _EFFECT_NODES):
        return True
    if isinstance(e, ir.IntrinsicCall) and (e.out_args or e.name in _EFFECT_INTRINSICS):
        return True
    return any(has_effects(c) for c in children(e))
