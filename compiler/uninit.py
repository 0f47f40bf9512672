"""fxc's warning X4000, "use of potentially uninitialized variable (name)": a definite-assignment
dataflow over the checked IR.

One forward pass per function reachable from the entry point (fxc compiles nothing else). The
state at each point maps every tracked variable to the bit mask of its components that are
assigned on *every* path reaching that point; an unreachable point has no state (None), so
`return`, `discard`, `break` and `continue` paths drop out of the merge that follows them.

What is tracked: locals declared without an initialiser, and `out` parameters (which start
unassigned). Everything else is assigned from the start: `in`/`inout` parameters, locals with an
initialiser, static locals and globals (zero-initialised or set by the application).

Granularity: scalars, vectors and matrices per component (row-major), so `float4 c; c.rgb = x;
return c;` warns about `c.a`. Arrays and structs are one unit, approximated optimistically: a write
to any element or member assigns the whole, so the analysis never warns where every element is
written one by one (fxc, which tracks elements, may then warn where we do not). A vector or matrix
indexed by a non-constant index is approximated the same way: the write assigns every component it
may reach, and the read needs only one of them assigned.

Control flow: `if` merges both branches (intersection; no `else` merges with the state before;
a constant condition keeps only the branch taken, as fxc's folding does). A loop whose body may
run zero times assigns nothing; one that runs at least once (a static trip count >= 1 from
`loops.loop_bounds`, which fxc knows because it unrolls, or a `do` loop) assigns what its first
iteration assigns on every path to its end, intersected with its `break`s; `for (;;)` and
`while (true)` leave only through their `break`s. Reads in a loop body are checked against the
first iteration's state, the weakest (later iterations only add assignments to outer variables).
`switch`: each case starts from the selector's state merged with the fall-through of the case
before; the exit merges every `break`, the last case's fall-through, and the state before the
switch when there is no `default`. Loop bounds are upper bounds (a nested `j < i` loop counts its
largest trip), so a loop that runs zero times on its first outer iteration may be missed.

Calls: an `out` argument (user functions and intrinsics such as sincos) is assigned by the call;
an `inout` argument is read first. An `out` parameter must be fully assigned when its function
returns: the warning names it at the `return` statement, or at the parameter when the function
falls off its end. A parameter never assigned at all is the checker's error X3508, not said again.
Known difference from fxc, which unrolls before it looks: a condition on a loop counter is not
folded per iteration, so `for (i = 0; i < 4; i++) { if (i == 0) best = x; ... }` followed by a
read of `best` warns here and not in fxc (write such code with an initialiser).
Each variable is warned about once, at its first potentially uninitialized read in the pass's
evaluation order (source order, except that a `for` loop's step is visited after its body).
"""

from __future__ import annotations

from dataclasses import dataclass

from . import ir
from .consteval import fold
from .diagnostics import Diagnostics
from .ir_walk import children, written_variables
from .loops import Loop, loop_bounds
from .source import Span
from .types import MatrixType, ScalarType, Type, VectorType

State = dict[ir.Variable, int]  # variable -> mask of its components assigned on every path
_PATH_NODES = (ir.VarRef, ir.Swizzle, ir.MatrixElements, ir.Index, ir.Member)
_SELECTIONS = frozenset(_PATH_NODES[1:])
_PLAIN_SELECTIONS = frozenset((ir.Swizzle, ir.MatrixElements, ir.Member))  # no index expression in them


def check_uninitialized(module: ir.Module, diags: Diagnostics, known: dict[Loop, int | None] | None = None) -> None:
    """Add X4000 warnings for reads of variables that some path leaves unassigned.

    The functions analysed are the entry point and those its live code calls (found by the same
    pass, so reachability costs no walk of its own): fxc compiles nothing else. `known`:
    `loops.loop_bounds(module)` where the caller has it (else found when first needed).
    """
    bounds: dict[Loop, int | None] = dict(known) if known else {}
    seen: set[int] = set()
    pending = [module.entry] if module.entry is not None else []
    while pending:
        fn = pending.pop()
        if id(fn) in seen or fn.body is None:
            continue
        seen.add(id(fn))
        flow = _Flow(module, diags, bounds, fn)
        flow.run()
        pending.extend(flow.callees)


def _components(t: Type) -> tuple[int, ...] | None:
    """The component indices a whole variable of type `t` has; None: tracked as one unit."""
    if isinstance(t, ScalarType):
        return (0,)
    if isinstance(t, VectorType):
        return tuple(range(t.size))
    if isinstance(t, MatrixType):
        return tuple(range(t.rows * t.cols))
    return None


def _mask(components: tuple[int, ...]) -> int:
    m = 0
    for c in components:
        m |= 1 << c
    return m


def _constant_index(e: ir.Expr) -> int | None:
    value = e.value if isinstance(e, ir.Const) else fold(e)
    if value is None or len(value) != 1 or isinstance(value[0], bool):
        return None
    return int(value[0])


@dataclass
class _Path:
    """An l-value-shaped expression: its root variable and which of the root's components it
    names (None: the whole root), `loose` when a non-constant index makes that a may-set."""

    var: ir.Variable
    components: tuple[int, ...] | None
    loose: bool
    indices: list[ir.Expr]  # index subexpressions: evaluated (read) wherever the path is


def _path(e: ir.Expr) -> _Path | None:
    """The path `e` names, or None when it is not a variable seen through selections."""
    chain: list[ir.Expr] = []
    while isinstance(e, _PATH_NODES) and not isinstance(e, ir.VarRef):  # a loop: chains may be deep
        chain.append(e)
        e = e.base  # type: ignore[attr-defined]
    if not isinstance(e, ir.VarRef):
        return None
    p = _Path(e.var, _components(e.var.type), False, [])
    for sel in reversed(chain):
        if isinstance(sel, ir.Index):
            p.indices.append(sel.index)
        if p.components is not None:
            p.components = _select(sel, p.components, p)
    return p


def _select(sel: ir.Expr, comps: tuple[int, ...], p: _Path) -> tuple[int, ...] | None:
    """The root components `sel` picks out of its base's `comps` (None: the whole root)."""
    try:
        if isinstance(sel, ir.Swizzle):
            return tuple(comps[c] for c in sel.components)
        if isinstance(sel, ir.MatrixElements):
            cols = sel.base.type.cols  # type: ignore[attr-defined]
            return tuple(comps[r * cols + c] for r, c in sel.elements)
        if isinstance(sel, ir.Index) and isinstance(sel.base.type, VectorType | MatrixType | ScalarType):
            base = sel.base.type
            width = base.cols if isinstance(base, MatrixType) else 1
            k = _constant_index(sel.index)
            if k is None or not 0 <= k * width < len(comps):
                p.loose = True  # any of them
                return comps
            return comps[k * width : (k + 1) * width]
    except (IndexError, AttributeError):  # a malformed selection: treat as the whole variable
        pass
    return None


class _Target:
    """Where `break` (and, for loops, `continue`) states of the innermost construct collect.
    (A plain class with slots: one is made per loop and switch, and a dataclass's default
    factories cost a call each.)"""

    __slots__ = ("is_loop", "breaks", "continues")

    def __init__(self, is_loop: bool) -> None:
        self.is_loop = is_loop
        self.breaks: list[State] = []
        self.continues: list[State] = []


def _merge(*states: State | None) -> State | None:
    """The intersection of the reachable states (None: none is reachable)."""
    live = [s for s in states if s is not None]
    if not live:
        return None
    if len(live) == 1:
        return live[0]
    first, rest = live[0], live[1:]
    return {v: m & _and(rest, v) for v, m in first.items()}


def _gains(before: State, after: State) -> bool:
    """Whether `after` assigns a component of a variable live `before` that `before` does not."""
    return any(after.get(v, 0) & ~m for v, m in before.items())


def _and(states: list[State], var: ir.Variable) -> int:
    m = -1
    for s in states:
        m &= s.get(var, 0)
    return m


class _Flow:
    """The analysis of one function."""

    def __init__(self, module: ir.Module, diags: Diagnostics, bounds: dict, fn: ir.Function) -> None:
        self.module, self.diags, self.bounds, self.fn = module, diags, bounds, fn
        self.full: dict[ir.Variable, int] = {}  # tracked variable -> mask of all its components
        self.warned: set[int] = set()
        self.targets: list[_Target] = []
        self.outs = [p for p in fn.params if p.direction is ir.Direction.OUT]
        self.callees: list[ir.Function] = []

    def run(self) -> None:
        assert self.fn.body is not None
        state: State = {}
        if self.outs:
            written = written_variables(self.fn.body)
            self.outs = [p for p in self.outs if id(p) in written]  # never written: X3508 says so
        for p in self.outs:
            self._track(p, state)
        end = self._stmt(self.fn.body, state)
        if end is not None:
            for p in self.outs:
                self._check_out(p, end, p.span)

    # ---------------------------------------------------------------- variables
    def _track(self, var: ir.Variable, state: State) -> None:
        comps = _components(var.type)
        self.full[var] = _mask(comps) if comps is not None else 1
        state[var] = 0

    def _warn(self, var: ir.Variable, span: Span | None) -> None:
        self.warned.add(id(var))
        self.diags.warning("X4000", f"use of potentially uninitialized variable ({var.name})", span)

    def _check_out(self, p: ir.Variable, state: State, span: Span | None) -> None:
        if id(p) not in self.warned and state.get(p, 0) != self.full[p]:
            self._warn(p, span)

    def _read(self, p: _Path, span: Span | None, state: State) -> None:
        full = self.full.get(p.var)
        if full is None or id(p.var) in self.warned:
            return
        needed = full if p.components is None else _mask(p.components)
        have = state.get(p.var, 0) & needed
        if (have == 0) if p.loose else (have != needed):
            self._warn(p.var, span)

    def _write(self, p: _Path, state: State) -> None:
        full = self.full.get(p.var)
        if full is not None:
            state[p.var] = state.get(p.var, 0) | (full if p.components is None else _mask(p.components))

    # ---------------------------------------------------------------- expressions
    def _expr(self, root: ir.Expr, state: State) -> None:
        """Check the reads of `root` and apply its writes, in evaluation order.

        An explicit stack (last in, first out), not recursion: expressions may nest thousands deep.
        Its items are expressions to evaluate, or a finished path to read ("read") or write ("write").
        A path without index expressions is read at once (nothing is evaluated before its read).
        """
        stack: list[ir.Expr | tuple[str, _Path, Span | None]] = [root]
        pop, push, extend = stack.pop, stack.append, stack.extend
        full = self.full
        while stack:
            e = pop()
            t = type(e)
            while t is ir.Binary:  # the commonest inner node: down its left operand in this loop, its
                if type(e.right) is not ir.Const:  # right one pushed (literals read nothing: not at all)
                    push(e.right)
                e = e.left
                t = type(e)
            if t is tuple:
                kind, p, span = e
                if kind == "read":
                    self._read(p, span, state)
                else:
                    self._write(p, state)
                continue
            if t is ir.VarRef:  # the commonest node: no path object for a whole variable
                var = e.var
                if var in full and id(var) not in self.warned and state.get(var, 0) & full[var] != full[var]:
                    self._warn(var, e.span)
                continue
            if t is ir.Const:
                continue
            if t in _SELECTIONS:
                root = e.base
                while type(root) in _PLAIN_SELECTIONS:
                    root = root.base
                if t is not ir.Index and type(root) is ir.VarRef and root.var not in full:
                    continue  # a part of a variable assigned from the start, no index to evaluate
                p = _path(e)
                if p is not None:
                    if p.indices:
                        push(("read", p, e.span))
                        extend(reversed(p.indices))
                    else:
                        self._read(p, e.span, state)
                    continue
            if t is ir.Assign:
                self._push_write(stack, e.target)
                push(e.value)
            elif t is ir.Call:
                self.callees.append(e.function)
                params = e.function.params
                pairs = list(zip(e.args, params, strict=False))
                for a, p_ in reversed(pairs):  # after the call: out and inout arguments are written
                    if p_.direction is not ir.Direction.IN:
                        self._push_write(stack, a)
                for a, p_ in reversed(pairs):  # first: in and inout arguments are read (copied in)
                    if p_.direction is not ir.Direction.OUT:
                        push(a)
            elif t is ir.IntrinsicCall:
                for i in reversed(e.out_args):
                    self._push_write(stack, e.args[i])
                extend(reversed([a for i, a in enumerate(e.args) if i not in e.out_args]))
            else:
                extend(reversed(children(e)))

    def _push_write(self, stack: list, target: ir.Expr) -> None:
        """Schedule a write to `target`: its index expressions are read first."""
        if type(target) is ir.VarRef and target.var not in self.full:
            return  # a variable assigned from the start: its write changes nothing
        p = _path(target)
        if p is None:
            stack.append(target)
            return
        stack.append(("write", p, None))
        stack.extend(reversed(p.indices))

    # ---------------------------------------------------------------- statements
    def _stmt(self, s: ir.Stmt, state: State | None) -> State | None:
        """The state after `s`, given the state before it (None: unreachable, nothing checked)."""
        if state is None:
            return None
        handler = _STATEMENTS.get(type(s))
        return state if handler is None else handler(self, s, state)

    def _block(self, s: ir.Block, state: State | None) -> State | None:
        for inner in s.body:
            state = self._stmt(inner, state)
        return state

    def _declare(self, s: ir.Declare, state: State) -> State:
        if s.init is not None:
            self._expr(s.init, state)
        elif s.var.kind is ir.VarKind.LOCAL:
            self._track(s.var, state)
        return state

    def _expr_stmt(self, s: ir.ExprStmt, state: State) -> State:
        self._expr(s.expr, state)
        return state

    def _return(self, s: ir.Return, state: State) -> None:
        if s.value is not None:
            self._expr(s.value, state)
        for p in self.outs:
            self._check_out(p, state, s.span)
        return None

    def _discard(self, s: ir.Discard, state: State) -> None:
        return None

    def _break(self, s: ir.Break, state: State) -> None:
        if self.targets:
            self.targets[-1].breaks.append(state)
        return None

    def _continue(self, s: ir.Continue, state: State) -> None:
        loop = next((t for t in reversed(self.targets) if t.is_loop), None)
        if loop is not None:
            loop.continues.append(state)
        return None

    def _if(self, s: ir.If, state: State) -> State | None:
        self._expr(s.condition, state)
        taken = _constant_truth(s.condition)
        if taken is True:
            return self._stmt(s.then, state)
        if taken is False:
            return self._stmt(s.otherwise, state) if s.otherwise is not None else state
        then = self._stmt(s.then, dict(state))
        otherwise = self._stmt(s.otherwise, dict(state)) if s.otherwise is not None else state
        return _merge(then, otherwise)

    def _loop(self, s: Loop, state: State) -> State | None:
        t = type(s)  # (the loop classes have no subclasses)
        if t is ir.For:
            for init in s.init:
                state = self._stmt(init, state)  # type: ignore[assignment]
                if state is None:
                    return None
        condition = s.condition
        truth = None if condition is None else _constant_truth(condition)
        forever = condition is None or truth is True
        if condition is not None and t is not ir.DoWhile:
            self._expr(condition, state)
            if truth is False:
                return state  # the body never runs: fxc drops it, and so nothing in it is checked
        target = _Target(is_loop=True)
        self.targets.append(target)
        try:
            end = self._stmt(s.body, dict(state))
        finally:
            self.targets.pop()
        if target.continues:  # (without any, the merge is `end` itself)
            end = _merge(end, *target.continues)
        if end is not None:
            if t is ir.For:
                for step in s.step:
                    self._expr(step, end)
            elif t is ir.DoWhile:
                self._expr(s.condition, end)
        if forever:
            return _merge(*target.breaks)
        once = _merge(end, *target.breaks) if target.breaks else end  # the exit if the body runs at least once
        if once is not None and _gains(state, once) and self._runs_once(s):  # the trip count only when it matters
            return once
        return _merge(state, end, *target.breaks)

    def _runs_once(self, s: Loop) -> bool:
        if isinstance(s, ir.DoWhile):
            return True
        if not self.bounds:
            self.bounds.update(loop_bounds(self.module))  # once per module, and only when needed
            self.bounds.setdefault(s, None)  # non-empty even for a module whose loops are not found
        trips = self.bounds.get(s)
        return trips is not None and trips >= 1

    def _switch(self, s: ir.Switch, state: State) -> State | None:
        self._expr(s.selector, state)
        target = _Target(is_loop=False)
        self.targets.append(target)
        fallthrough: State | None = None
        try:
            for case in s.cases:
                current = _merge(dict(state), fallthrough)
                for inner in case.body:
                    current = self._stmt(inner, current)
                fallthrough = current
        finally:
            self.targets.pop()
        has_default = any(None in case.labels for case in s.cases)
        return _merge(fallthrough, *target.breaks, None if has_default else state)


# statement class -> its transfer function (one lookup, not a chain of isinstance tests per statement)
_STATEMENTS = {
    ir.Block: _Flow._block,
    ir.Declare: _Flow._declare,
    ir.ExprStmt: _Flow._expr_stmt,
    ir.If: _Flow._if,
    ir.Return: _Flow._return,
    ir.Discard: _Flow._discard,
    ir.Break: _Flow._break,
    ir.Continue: _Flow._continue,
    ir.For: _Flow._loop,
    ir.While: _Flow._loop,
    ir.DoWhile: _Flow._loop,
    ir.Switch: _Flow._switch,
}


def _constant_truth(condition: ir.Expr) -> bool | None:
    """True/False for a condition fxc folds, None when it depends on the pixel."""
    value = condition.value if isinstance(condition, ir.Const) else fold(condition)
    if value is None or len(value) != 1:
        return None
    return bool(value[0])
