"""Static trip counts of loops, and fxc's ps_2_0 rule that every loop must unroll.

`loop_bounds` recognises the canonical counting loops:
    for (int i = a; i < b; i += c)   (also <=, >, >=, !=, ==, i++, i--, i -= c, i *= c, float counters,
                                      several counters stepped together: `i++, j += 2`)
where a, b and c are what fxc's constant propagation folds: literals, `#define`s, `static const`
and `const` globals, `static` globals nothing writes, locals that are assigned once (their
declaration) from such values (`int n = 4; for (...; i < n; ...)`), the value a variable was
given by the statements just before the loop, arithmetic of all of these, and the counters of
enclosing bounded loops (`for (j = 0; j < i; j++)` inside a loop over i is bounded by i's largest
value: triangular loops). The steps only write the counters and the body never writes them.
`while`/`do` loops are bounded when their condition is a constant false, or when they count a
variable set to a constant before the loop and stepped once by a statement at the top level of the
body (with no `continue` before the step).
The count is found by running the counter with HLSL's arithmetic (float32 floats, 32-bit ints
truncating toward zero), so `for (float x = 0; x < 1; x += 0.1)` gives what the GPU does.
A loop that `break`s early still gets its full count: the bound is an upper bound.
"""

from __future__ import annotations

import bisect
import itertools
import math
import operator
import struct
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

from . import ir
from .consteval import fold
from .diagnostics import Diagnostic, Diagnostics, Severity
from .ir_walk import LOOPS, child_statements, children, expressions, statements, written_variables
from .types import ScalarKind, ScalarType, VectorType

MAX_TRIPS = 4096  # a counting loop running longer than this is treated as unbounded
UNROLL_LIMIT = 1024  # fxc gives up unrolling after this many iterations
MAX_COMBINATIONS = 4096  # outer-counter value combinations tried for a nested bound
# Steps of the simulation (and counter values collected for inner loops) one file's search may
# take: a nest of two loops each about MAX_TRIPS long that arithmetic cannot count (a `!=` test,
# mixed int/uint counters, a triangular bound) simulated every outer value, millions of steps
# (minutes). Past the budget a loop has no static bound, as fxc gives up on such nests.
MAX_WORK = 1 << 16

Loop = ir.For | ir.While | ir.DoWhile
# Enum members as module names: a lookup on the enum class costs a call (~80 ns in Python 3.11),
# and these are asked per declaration, per loop and per evaluated operand.
_LOCAL, _CONST_GLOBAL, _STATIC_GLOBAL = ir.VarKind.LOCAL, ir.VarKind.CONST_GLOBAL, ir.VarKind.STATIC_GLOBAL
_BOOL, _INT, _UINT = ScalarKind.BOOL, ScalarKind.INT, ScalarKind.UINT
_SPLAT, _KIND = ir.ConvertMode.SPLAT, ir.ConvertMode.KIND
_NUMBERS = (bool, int, float)
Value = bool | int | float


class _NotConstant(Exception):
    pass


class _Work:
    """What is left of MAX_WORK for one module's search (shared by all its `_Known`s)."""

    __slots__ = ("left",)

    def __init__(self) -> None:
        self.left = MAX_WORK

    def spend(self, steps: int) -> bool:
        """Take `steps` from the budget; False once it is spent."""
        self.left -= steps
        return self.left >= 0


def loop_bounds(module: ir.Module) -> dict[Loop, int | None]:
    """Every loop of the module -> its static trip count (an upper bound), or None."""
    if not _has_loops(module):
        return {}  # the search below walks every expression of every function: not for nothing
    return _search(module)


def _search(module: ir.Module) -> dict[Loop, int | None]:
    """`loop_bounds` of a module known to have loops."""
    # what each function writes, walked once for both uses below (a walk of every expression),
    # and what each of its statements writes, kept for the walk (`_written`)
    memo: dict[object, set[int]] = {}
    written = {id(fn): _written(fn.body, memo) for fn in module.functions if fn.body is not None}
    consts = _constant_globals(module, written)
    found: dict[Loop, int | None] = {}
    work = _Work()
    for fn in module.functions:
        if fn.body is not None:
            known = _Known(consts, _single_definitions(fn.body, written[id(fn)]), written_by=memo, work=work)
            _walk(fn.body, {}, known, found, [])
    return found


def check_loops(module: ir.Module, diags: Diagnostics) -> dict[Loop, int | None] | None:
    """ps_2_0 has no loop instructions: fxc must unroll every loop, or it fails with X3511.
    Returns the bounds it found (for the slot estimator: the search walks every expression),
    or None where it had no need of them."""
    if not module.profile.startswith("ps_2"):
        return None
    if not _has_loops(module):
        return {}  # no loop, no bounds: as loop_bounds finds
    live = _reachable_loops(module)
    bounds = _search(module)
    message = ("unable to unroll loop, loop does not appear to terminate in a timely manner "
               f"({UNROLL_LIMIT} iterations); ps_2_0 needs loops with a constant trip count")
    # built here and added at once: what `diags.error` makes, without its call and notes tuple
    # per loop (a megabyte of loops that don't unroll is thousands of these)
    diags.extend([Diagnostic(Severity.ERROR, "X3511", message, loop.span) for loop, trips in bounds.items()
                  if (trips is None or trips > UNROLL_LIMIT) and (live is None or loop in live)])
    return bounds


def _has_loops(module: ir.Module) -> bool:
    """Whether any function has a loop: a walk of the statements alone, no expression (a
    megabyte expression costs seconds to walk, and most shaders have no loop)."""
    return any(isinstance(s, LOOPS) for fn in module.functions for s in statements(fn.body))


def _reachable_loops(module: ir.Module) -> set[Loop] | None:
    """Loops of the entry point and the functions it calls: fxc compiles nothing else. None: every
    loop of the module (only the entry point has loops)."""
    entry = module.entry
    if entry is None:
        return set()
    if not any(isinstance(s, LOOPS)
               for fn in module.functions if fn is not entry for s in statements(fn.body)):
        # only the entry point has loops: no call graph is needed (its walk of every expression
        # costs as much as the rest of the loop search), nor a set of them (a walk of its statements)
        return None
    seen: set[int] = set()
    loops: set[Loop] = set()
    pending = [entry]
    while pending:
        fn = pending.pop()
        if id(fn) in seen or fn.body is None:
            continue
        seen.add(id(fn))
        stack: list[ir.Stmt] = [fn.body]
        while stack:
            s = stack.pop()
            if isinstance(s, LOOPS):
                loops.add(s)
            exprs = expressions(s)
            while exprs:
                e = exprs.pop()
                if isinstance(e, ir.Call):
                    pending.append(e.function)
                exprs.extend(children(e))
            stack.extend(child_statements(s))
    return loops


# --------------------------------------------------------------------------- what is known
Env = dict[ir.Variable, list[Value]]  # enclosing loops' counters -> the values they take
Steps = list[tuple[ir.Variable, ir.Expr]]  # (counter, its new value), in the order they run


@dataclass(frozen=True)
class _Known:
    """What constant propagation knows in one function: folded globals, and the locals assigned
    once (by their declaration), as their initialisers, evaluated where they are read (so a local
    set from an outer counter, `int n = i + 1;`, bounds an inner loop for each of i's values)."""

    values: dict[ir.Variable, Value | tuple[Value, ...]]
    definitions: dict[ir.Variable, ir.Expr]
    # For one loop: what the statements just before it left in the locals its bound reads. Only
    # the loop's own expressions see these; a definition is evaluated without them (its values
    # are those of where it stands, which later statements may have changed).
    before: dict[ir.Variable, ir.Expr] = field(default_factory=dict)
    # id of an expression -> the variables it reads (`_variables`), shared by every _Known of one
    # function's search: a loop's bound asks for its condition's variables four times over
    read_by: dict[int, list[ir.Variable]] = field(default_factory=dict, compare=False)
    # statement or expression -> `written_variables` of it, shared likewise (`written`); keyed by
    # the node itself (IR nodes hash by identity), not by its id: no call to make the key
    written_by: dict[object, set[int]] = field(default_factory=dict, compare=False)
    work: _Work = field(default_factory=_Work, compare=False)  # the module's, shared likewise

    def with_before(self, before: dict[ir.Variable, ir.Expr]) -> _Known:
        return _Known(self.values, self.definitions, before, self.read_by, self.written_by, self.work) if before else self

    def definition(self, var: ir.Variable) -> tuple[ir.Expr, _Known] | None:
        """The expression `var` holds, and what that expression may be evaluated with."""
        if var in self.before:
            return self.before[var], self.without_before()
        if var in self.definitions:
            return self.definitions[var], self.without_before()
        return None

    def defined(self, var: ir.Variable) -> ir.Expr | None:
        """`definition(var)`'s expression alone (what the walks of reads ask)."""
        found = self.before.get(var)
        return self.definitions.get(var) if found is None else found

    def without_before(self) -> _Known:
        # self where nothing stands before (a simulation reads definitions at every step: no
        # _Known made for each read)
        return _Known(self.values, self.definitions, read_by=self.read_by, written_by=self.written_by,
                      work=self.work) if self.before else self

    def variables(self, e: ir.Expr) -> Sequence[ir.Variable]:
        """`_variables(e)`, found once per expression (a leaf without a walk or a memo entry: most
        starts, bounds and steps are literals or one variable)."""
        t = type(e)
        if t is ir.Const:
            return ()
        if t is ir.VarRef:
            return (e.var,)
        if t is ir.Binary:  # `i < n`, `i + 1`: most conditions and steps, read without a walk or a memo entry
            left, right = e.left, e.right
            a, b = type(left), type(right)
            if a is ir.VarRef and b is ir.Const:
                return (left.var,)
            if a is ir.Const and b is ir.VarRef:
                return (right.var,)
            if a is ir.VarRef and b is ir.VarRef:
                return (left.var,) if left.var is right.var else (left.var, right.var)
        found = self.read_by.get(id(e))
        if found is None:
            found = self.read_by[id(e)] = _variables(e)
        return found

    def written(self, code: ir.Stmt | ir.Expr) -> set[int]:
        """`_written(code)` with the search's memo (looked up here first: most asks find it)."""
        found = self.written_by.get(code)
        return _written(code, self.written_by) if found is None else found


def _written(code: ir.Stmt | ir.Expr, memo: dict[object, set[int]]) -> set[int]:
    """`written_variables(code)`, found once per statement or expression (shared: not to be
    changed). The search asks it of each function's body, a block's table of writers of each of
    its statements, a while loop's bound of its condition and of each statement of its body: a
    block's or a while loop's set is made as the union of its parts', so each part is walked once."""
    found = memo.get(code)
    if found is None:
        t = type(code)
        if t is ir.Block:
            found = set()
            for x in code.body:
                inner = memo.get(x)
                if inner is None:
                    u = type(x)  # a leaf statement walked here: no call of this per declaration
                    if u is ir.Block or u is ir.While or u is ir.DoWhile:
                        inner = _written(x, memo)
                    elif u is ir.Declare and (x.init is None or type(x.init) in _LEAVES):
                        inner = memo[x] = _NOTHING  # `float k = 0;`: most declarations write nothing
                    else:
                        inner = memo[x] = written_variables(x)
                    if not inner:
                        continue
                found |= inner
        elif t is ir.While or t is ir.DoWhile:
            found = _written(code.condition, memo) | _written(code.body, memo)
        else:
            found = written_variables(code)
        memo[code] = found
    return found


_LEAVES = frozenset((ir.VarRef, ir.Const))  # expressions that hold no other
_NOTHING: frozenset[int] = frozenset()  # what a statement that writes nothing writes (shared: never changed)


def _constant_globals(module: ir.Module, by_function: dict[int, set[int]]) -> dict[ir.Variable, Value | tuple[Value, ...]]:
    """`static const` / `const` globals, and `static` globals no function writes, that fold.
    `by_function`: id of each function with a body -> `written_variables` of its body."""
    written: set[int] = set().union(*by_function.values())
    consts: dict[ir.Variable, Value | tuple[Value, ...]] = {}
    for var in module.globals:
        if var.kind is _CONST_GLOBAL or (var.kind is _STATIC_GLOBAL and id(var) not in written):
            value = fold(var.initializer) if var.initializer is not None else None
            if value is None and var.kind is _STATIC_GLOBAL and var.initializer is None:
                value = _zero(var)
            if value is not None and all(isinstance(v, _NUMBERS) for v in value):
                consts[var] = value[0] if len(value) == 1 else value
    return consts


def _zero(var: ir.Variable) -> tuple[Value, ...] | None:
    """An uninitialised static is zero (HLSL); only scalars and vectors are of use here."""
    t = var.type
    if isinstance(t, ScalarType):
        return (t.kind.is_float and 0.0 or 0,)
    if isinstance(t, VectorType):
        return (0,) * t.size
    return None


def _single_definitions(body: ir.Block, written: set[int]) -> dict[ir.Variable, ir.Expr]:
    """Locals declared with an initialiser and never written again (`written`: `written_variables(body)`)."""
    return {
        s.var: s.init
        for s in statements(body)
        if type(s) is ir.Declare and s.init is not None and s.var.kind is _LOCAL
        and id(s.var) not in written
    }


# --------------------------------------------------------------------------- walking
class _Writers:
    """For one block: which of its statements declare or may write each variable, in order, found
    in one pass (built when first asked). A loop's bound looks back for its counter's start: walking
    back statement by statement made n loops after n declarations cost n**2 walks of statements."""

    __slots__ = ("body", "known", "_at")

    def __init__(self, body: list[ir.Stmt], known: _Known) -> None:
        self.body = body
        self.known = known  # for `_Known.written`
        self._at: dict[int, list[int]] | None = None

    def last_before(self, var: ir.Variable, end: int) -> ir.Stmt | None:
        """The last statement before position `end` that declares or may write `var`."""
        if self._at is None:
            at: defaultdict[int, list[int]] = defaultdict(list)
            # the memo read directly (a block's statements are mostly in it already: a call less per
            # statement of a long block)
            memo, written = self.known.written_by, self.known.written
            for i, stmt in enumerate(self.body):
                ids = memo.get(stmt)
                if ids is None:
                    ids = written(stmt)
                for v in ids:
                    at[v].append(i)
                if type(stmt) is ir.Declare and id(stmt.var) not in ids:  # (no set made per declaration)
                    at[id(stmt.var)].append(i)
            self._at = at
        positions = self._at.get(id(var), ())
        k = bisect.bisect_left(positions, end)
        return self.body[positions[k - 1]] if k else None


class _Before:
    """The statements before position `end` of a body, read backwards, without copying them
    (a slice per statement made a block of n statements cost n**2)."""

    __slots__ = ("body", "end", "writers")

    def __init__(self, body: list[ir.Stmt], end: int, writers: _Writers | None = None) -> None:
        self.body, self.end, self.writers = body, end, writers

    def __reversed__(self) -> Iterator[ir.Stmt]:
        return (self.body[i] for i in range(self.end - 1, -1, -1))


Siblings = Sequence[ir.Stmt] | _Before  # what stands before a loop in its block, read backwards


# The statements `_walk` looks into; the others (declarations, expressions, returns...) hold no loop.
# (a set of classes: one lookup per statement of a long block, not six isinstance tests)
_COMPOUND = frozenset((ir.Block, ir.For, ir.While, ir.DoWhile, ir.If, ir.Switch))


def _walk(s: ir.Stmt, env: Env, known: _Known, found: dict, siblings: Siblings) -> None:
    t = type(s)  # compared by identity: the statement classes have no subclasses
    if t is ir.Block:
        _walk_list(s.body, env, known, found)
        return
    if t is ir.For:
        trips, values = _for_bound(s, env, known, siblings)
        found[s] = trips
        for init in s.init:
            _walk(init, env, known, found, [])
        _walk(s.body, {**env, **values}, known, found, [])
        return
    if t is ir.While or t is ir.DoWhile:
        found[s] = _while_bound(s, env, known, siblings)
        _walk(s.body, env, known, found, [])
        return
    if t is ir.If:
        _walk(s.then, env, known, found, [])
        if s.otherwise is not None:
            _walk(s.otherwise, env, known, found, [])
    elif t is ir.Switch:
        for case in s.cases:
            _walk_list(case.body, env, known, found)


def _walk_list(body: list[ir.Stmt], env: Env, known: _Known, found: dict) -> None:
    """`_walk` of each statement of a block or a switch case, with what stands before it (only
    compound statements are walked: a call and a `_Before` per declaration were most of the cost
    of a long block)."""
    writers = None  # made for the first compound statement: most loop bodies have none
    for i, inner in enumerate(body):
        if type(inner) in _COMPOUND:
            if writers is None:
                writers = _Writers(body, known)
            _walk(inner, env, known, found, _Before(body, i, writers))


# --------------------------------------------------------------------------- for loops
def _for_bound(s: ir.For, env: Env, known: _Known, siblings: Siblings) -> tuple[int | None, Env]:
    """(trip count or None, the values each counter takes at the top of the body)."""
    starts: dict[ir.Variable, ir.Expr] = {}
    for init in s.init:
        if isinstance(init, ir.Declare) and init.init is not None:
            starts[init.var] = init.init
        elif isinstance(init, ir.ExprStmt):
            for e in _flatten(init.expr):
                if isinstance(e, ir.Assign) and isinstance(e.target, ir.VarRef):
                    starts[e.target.var] = e.value
    if s.condition is None or not s.step:
        return None, {}
    steps: Steps = []
    for step in (e for x in s.step for e in _flatten(x)):
        if not (isinstance(step, ir.Assign) and isinstance(step.target, ir.VarRef)):
            return None, {}
        steps.append((step.target.var, step.value))
    counters = list(dict.fromkeys(var for var, _ in steps))
    if any(_writes(s.body, c) or _writes(s.condition, c) for c in counters):
        return None, {}
    for c in counters:
        if c not in starts and (before := _last_definition(siblings, c)) is not None:
            starts[c] = before
    # A counter without a known start (stepped alongside, `i++, k++`) is left out if nothing reads it.
    needed = {**_reads([s.condition], known), **_reads([v for c, v in steps if c in starts], known)}
    if any(c not in starts and c in needed for c in counters):
        return None, {}
    steps = [(c, v) for c, v in steps if c in starts]
    known = known.with_before(_definitions_before(siblings, s, [v for v in needed if v not in counters], known))
    # the values the counters take are the bounds of loops inside (thousands per loop: only for those)
    nested = any(isinstance(x, LOOPS) for x in statements(s.body))
    return _simulate({c: starts[c] for c in counters if c in starts}, s.condition, steps, env, known, False, nested)


def _flatten(e: ir.Expr) -> list[ir.Expr]:
    """The expressions of a comma expression (`i++, j--`), else `e` itself."""
    return [x for inner in e.exprs for x in _flatten(inner)] if isinstance(e, ir.Sequence) else [e]


def _definitions_before(siblings: Siblings, loop: ir.Stmt, variables: Iterable[ir.Variable],
                        known: _Known) -> dict[ir.Variable, ir.Expr]:
    """The values the statements before the loop leave in the locals its bound reads, when the loop
    writes neither the local nor anything its value reads."""
    out = {}
    for var in variables:
        if var in known.values or var in known.definitions or var.kind is not _LOCAL or _writes(loop, var):
            continue
        value = _last_definition(siblings, var)
        if value is not None and not any(_writes(loop, v) for v in _reads([value], known)):
            out[var] = value
    return out


def _simulate(
    starts: dict[ir.Variable, ir.Expr],
    condition: ir.Expr,
    steps: Steps,
    env: Env,
    known: _Known,
    test_after: bool,
    values_wanted: bool = True,
) -> tuple[int | None, Env]:
    """Run the counters for every combination of enclosing-counter values; the largest count wins.
    Gives the values each counter takes, where `values_wanted` (else none: {})."""
    used: list[ir.Variable] = []  # the enclosing counters read (directly or through definitions)
    if env or known.before or known.definitions:  # (else there is neither: no walk of the expressions)
        exprs = [condition, *starts.values(), *(v for _, v in steps)]
        direct = {v for e in exprs for v in known.variables(e)}
        through = _through_definitions(direct, known)
        if through and not through.isdisjoint(starts):  # a local set from a counter before the loop
            return None, {}
        used = [v for v in env if v in direct or v in through]  # (what `_reads(exprs)` holds)
    if used:
        combos = list(itertools.islice(itertools.product(*(env[v] for v in used)), MAX_COMBINATIONS + 1))
        if len(combos) > MAX_COMBINATIONS:
            return None, {}
    else:
        combos = [()]  # what the product of no counters gives: one state, built without it
    best = 0
    values: dict[ir.Variable, set[Value]] = {c: set() for c in starts} if values_wanted else {}
    kept = values if values_wanted else None
    affine = _affine(starts, condition, steps, known)
    work = known.work
    for combo in combos:
        state: dict[ir.Variable, Value | tuple[Value, ...]] = dict(known.values)
        if used:
            state.update(zip(used, combo, strict=True))
        try:
            for counter, start in starts.items():
                state[counter] = _eval(start, state, known)
            counted = _count_affine(affine, state, known, test_after, kept) if affine is not None else None
            if counted is not None:
                if counted > MAX_TRIPS or not work.spend(1 + counted if values_wanted else 1):
                    return None, {}
                best = max(best, counted)
                continue
            trips = 0
            cap = min(MAX_TRIPS, work.left - 1)  # past it: no static count, or the budget is spent
            first = test_after
            while first or _truthy(_eval(condition, state, known)):
                first = False
                if values_wanted:
                    for counter in starts:
                        values[counter].add(state[counter])  # type: ignore[arg-type]
                trips += 1
                if trips > cap:
                    return None, {}
                for counter, step in steps:
                    state[counter] = _eval(step, state, known)
            work.spend(1 + trips)
        except _NotConstant:
            return None, {}
        best = max(best, trips)
    return best, {c: sorted(v, key=float) for c, v in values.items()} if values_wanted else {}


class _Affine(NamedTuple):
    """A loop of one counter stepped by a constant, tested against a constant: `c OP bound`
    (or `bound OP c`), then `c = c + delta` (or `c - delta`, `delta + c`)."""

    counter: ir.Variable
    read: ScalarKind  # the kind the condition reads the counter as
    compare: Callable[[Value, Value], bool]
    counter_left: bool  # `c OP bound`, else `bound OP c`
    bound: ir.Expr
    sign: int  # +1: c + delta, -1: c - delta
    delta: ir.Expr
    kind: ScalarKind  # of the step's result


_MONOTONE = {"<": operator.lt, ">": operator.gt, "<=": operator.le, ">=": operator.ge}
# `c != b` and `c == b` hold at all but one k (or at one only): counted by a division
_TESTS = {**_MONOTONE, "!=": operator.ne, "==": operator.eq}
_EXACT = 2**24  # integers up to this are exact in float32 (and far inside int32)


def _affine(starts: dict[ir.Variable, ir.Expr], condition: ir.Expr, steps: Steps, known: _Known) -> _Affine | None:
    """The loop as an `_Affine`, when it is one (else None: it is simulated step by step)."""
    if len(starts) != 1 or len(steps) != 1 or type(condition) is not ir.Binary or condition.op not in _TESTS:
        return None
    counter, step = steps[0]
    if type(step) is not ir.Binary or step.op not in ("+", "-"):
        return None
    left_is = type(step.left) is ir.VarRef and step.left.var is counter
    right_is = type(step.right) is ir.VarRef and step.right.var is counter
    if left_is == right_is or (right_is and step.op == "-"):
        return None
    delta = step.right if left_is else step.left
    ref = condition.left if type(condition.left) is ir.VarRef and condition.left.var is counter else condition.right
    if type(ref) is not ir.VarRef or ref.var is not counter:
        return None
    bound = condition.right if ref is condition.left else condition.left
    if counter in known.variables(bound) or counter in known.variables(delta):
        # they change as the counter does: simulated (through a single definition they cannot
        # read it: `_simulate` gives up on those first)
        return None
    try:
        read, kind, ref_kind = _kind(ref), _kind(step), _kind(step.left if left_is else step.right)
    except _NotConstant:
        return None
    if read is not kind or ref_kind is not kind or kind is _BOOL:
        return None
    return _Affine(counter, read, _TESTS[condition.op], ref is condition.left, bound, 1 if step.op == "+" else -1,
                   delta, kind)


def _count_affine(a: _Affine, state: dict, known: _Known, test_after: bool,
                  values: dict[ir.Variable, set[Value]] | None) -> int | None:
    """The trips of an affine loop from the counter's start in `state`, found by arithmetic (a
    search of the first value that fails the test, which moves one way): what the step by
    step simulation gives, without MAX_TRIPS evaluations per loop (thousands of loops of thousands
    of trips took minutes). Past MAX_TRIPS: MAX_TRIPS + 1. None where a value the counter may take
    is not an integer that float32 and int32 hold exactly (rounding, wrapping): simulated then.
    The values the counter takes are added to `values` (unless None)."""
    c0 = state[a.counter]
    try:
        b, d = _eval(a.bound, state, known), _eval(a.delta, state, known)
    except _NotConstant:
        return None  # the simulation says when (a step never taken is never evaluated)
    for x in (c0, b, d):
        if type(x) is not int and not (type(x) is float and x.is_integer()):  # (ints are int32s)
            return None
    low = 0 if a.kind is _UINT else -_EXACT
    last = c0 + a.sign * d * (MAX_TRIPS + 1)
    if not (low <= c0 <= _EXACT and low <= last <= _EXACT):
        return None
    step = a.sign * d
    compare, counter_left = a.compare, a.counter_left

    def holds(k: int) -> bool:
        # The simulation's counter after k steps is `_cast(c0 + k * step, kind)`, read as
        # `_cast(..., read)` (read is kind); every such value lies between c0 and `last`, so it is an
        # integer that float32 and int32 (uint32: not negative) hold exactly and the casts leave it
        # as it is. Python compares ints and floats exactly: no cast is needed to get the same answer.
        c = c0 + k * step
        return compare(c, b) if counter_left else compare(b, c)

    first = 1 if test_after else 0  # a do loop's first pass runs untested
    if compare is operator.ne or compare is operator.eq:
        trips = _count_equality(compare is operator.ne, b - c0, step, first, holds)
    elif holds(first):
        trips = _count_monotone(b - c0, step, first, holds)
    else:
        trips = first
    if trips > MAX_TRIPS:
        return MAX_TRIPS + 1
    if values is None:
        return trips
    taken = values[a.counter]
    if trips:
        taken.add(c0)
    if trips > 1:
        start, stop = int(c0) + int(step), int(c0) + int(step) * trips
        ints = range(start, stop, int(step)) if step else ()
        taken.update(ints if a.kind is not _FLOAT else map(float, ints))
    return trips


def _count_monotone(distance: int | float, step: int | float, first: int, holds: Callable[[int], bool]) -> int:
    """The first k from `first` at which a test monotone in k (`<`, `<=`, `>`, `>=` of
    `c0 + k * step` and b, `distance` = b - c0) fails, where it holds at `first`; MAX_TRIPS + 1
    where it holds up to MAX_TRIPS. The counter crosses b at k = distance / step: the first
    failure is one of the two integers there, confirmed by testing it and the k before it (a few
    tests per loop, not the twenty-odd of a search: thousands of loops of thousands of trips).
    A test that holds past that point (the counter moves away from b) is searched for: gallop
    (1, 2, 4... steps on) to a k where it fails, then bisect."""
    if step:
        near = max(int(distance // step), first + 1)
        for k in (near, near + 1):
            if k <= MAX_TRIPS and not holds(k) and holds(k - 1):
                return k  # it holds before k and not at k: under a monotone test, the first failure
    lo, span = first, 1
    while True:
        hi = min(lo + span, MAX_TRIPS)
        if not holds(hi):
            break
        if hi == MAX_TRIPS:
            return MAX_TRIPS + 1  # true at every k up to MAX_TRIPS
        lo, span = hi, span * 2
    while hi - lo > 1:  # holds(lo), not holds(hi)
        mid = (lo + hi) // 2
        if holds(mid):
            lo = mid
        else:
            hi = mid
    return hi


def _count_equality(not_equal: bool, distance: int | float, step: int | float, first: int,
                    holds: Callable[[int], bool]) -> int:
    """The first k from `first` at which `c0 + k * step != b` (not_equal) or `== b` fails, where
    `distance` is b - c0: the counter meets b at most once (at distance / step), so `!=` fails
    there and nowhere else, `==` holds there only. MAX_TRIPS + 1 where it never fails."""
    if not_equal:
        if step == 0 or distance % step or distance / step < first:
            return first if not holds(first) else MAX_TRIPS + 1
        return int(distance // step)
    if not holds(first):
        return first
    return MAX_TRIPS + 1 if step == 0 else first + 1


# --------------------------------------------------------------------------- while loops
def _while_bound(s: ir.While | ir.DoWhile, env: Env, known: _Known, siblings: Siblings) -> int | None:
    if not _reads_body_local_first(s, known):
        try:
            if not _truthy(_eval(s.condition, dict(known.values), known)):
                return 1 if isinstance(s, ir.DoWhile) else 0
        except _NotConstant:
            pass
    body = s.body.body if type(s.body) is ir.Block else [s.body]
    read = _reads([s.condition], known)
    written = known.written(s.condition)
    if written and any(id(v) in written for v in read):  # (a condition mostly writes nothing)
        return None
    body_writes = [known.written(x) for x in body] if read else []  # once, for every counter
    for counter in read:  # the variable the body steps, once, at its top level
        writes = [i for i, ids in enumerate(body_writes) if id(counter) in ids]
        if len(writes) != 1:
            continue
        step = body[writes[0]]
        if not (type(step) is ir.ExprStmt and type(step.expr) is ir.Assign
                and type(step.expr.target) is ir.VarRef and step.expr.target.var is counter):
            continue
        start = _last_definition(siblings, counter)
        at = writes[0]
        if start is None or (at and any(_has_continue(x) for x in body[:at])):  # a continue would skip the step
            continue
        # what `_reads([s.condition, step.expr.value])` holds, the condition's part reused
        needed = [v for v in {**read, **_reads([step.expr.value], known)} if v is not counter]
        inner = known.with_before(_definitions_before(siblings, s, needed, known))
        trips, _ = _simulate({counter: start}, s.condition, [(counter, step.expr.value)], env, inner,
                             type(s) is ir.DoWhile, values_wanted=False)
        if trips is not None:
            return trips
    return None


def _reads_body_local_first(s: ir.While | ir.DoWhile, known: _Known) -> bool:
    """Whether the condition is `k OP ...` with `k` a local the body writes (a counting loop):
    `_eval` of it would fail at its first operand (a written local is no constant, no single
    definition, nothing consteval folds), so the test of a constant condition is skipped: its
    raised and caught exception was a tenth of a while loop's search."""
    c = s.condition
    if type(c) is not ir.Binary or type(c.left) is not ir.VarRef:
        return False
    var = c.left.var
    return var.kind is _LOCAL and not var.is_const and id(var) in known.written(s.body)


def _last_definition(siblings: Siblings, var: ir.Variable) -> ir.Expr | None:
    """The constant-candidate value the statements just before a loop leave in `var`."""
    if type(siblings) is _Before and siblings.writers is not None:
        # Only the last statement that declares or writes `var` decides: the ones after it don't
        # touch it. Found by lookup, not by walking back.
        prev = siblings.writers.last_before(var, siblings.end)
        siblings = [] if prev is None else [prev]
    for prev in reversed(siblings):
        t = type(prev)  # (compared by identity: the statement classes have no subclasses)
        if t is ir.Declare and prev.var is var:
            return prev.init
        if (
            t is ir.ExprStmt
            and type(prev.expr) is ir.Assign
            and type(prev.expr.target) is ir.VarRef
            and prev.expr.target.var is var
        ):
            return prev.expr.value
        if _writes(prev, var):
            return None
    return None


def _has_continue(s: ir.Stmt) -> bool:
    t = type(s)
    if t not in _HOLDS_CONTINUE:
        return t is ir.Continue  # most are leaves: no walk of their (no) statements
    return any(_has_continue(c) for c in child_statements(s))


_HOLDS_CONTINUE = (ir.Block, ir.If, ir.Switch)  # a loop's continue belongs to that loop


# --------------------------------------------------------------------------- reads and writes
def _writes(code: ir.Stmt | ir.Expr, var: ir.Variable) -> bool:
    """Whether the statement or expression (anything nested in it) may write `var`."""
    return id(var) in written_variables(code)


def _variables(e: ir.Expr) -> list[ir.Variable]:
    """The variables `e` reads, each once, in source order."""
    found: dict[ir.Variable, None] = {}
    stack = [e]
    while stack:
        x = stack.pop()
        t = type(x)
        if t is ir.VarRef:
            found[x.var] = None
        elif t is ir.Binary:  # the commonest inner node: its operands without a list
            stack.append(x.right)
            stack.append(x.left)
        elif t is not ir.Const:  # the leaves: no operands to ask `children` for
            stack.extend(reversed(children(x)))
    return list(found)


def _reads(exprs: list[ir.Expr], known: _Known) -> dict[ir.Variable, None]:
    """The variables the expressions read, directly or through the single definitions they use
    (an ordered set: source order, so that every run tries the same counter first)."""
    found: dict[ir.Variable, None] = {}
    pending = [v for e in exprs for v in known.variables(e)]
    if not (known.before or known.definitions):
        return dict.fromkeys(pending)  # none is read through a definition: no lookup per variable
    pending.reverse()
    while pending:
        v = pending.pop()
        if v in found:
            continue
        found[v] = None
        definition = known.defined(v) if v not in known.values else None
        if definition is not None:
            pending.extend(reversed(known.variables(definition)))
    return found


def _through_definitions(direct: set[ir.Variable], known: _Known) -> set[ir.Variable]:
    """The variables read through the single definitions of the variables `direct` (those that
    expressions read)."""
    if not (known.before or known.definitions):
        return set()  # (no lookup per variable)
    inner = [found for v in direct if (found := known.defined(v)) is not None]
    return set(_reads(inner, known)) if inner else set()


# --------------------------------------------------------------------------- evaluation
_FLOAT32 = struct.Struct("<f")


def _f32(x: float) -> float:
    try:
        return _FLOAT32.unpack(_FLOAT32.pack(x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def _i32(x: int) -> int:
    return (x + 2**31) % 2**32 - 2**31


def _kind(e: ir.Expr) -> ScalarKind:
    t = e.type
    c = type(t)  # compared by identity (the type classes have no subclasses): no isinstance calls
    if c is ScalarType or (c is VectorType and t.size == 1):
        return t.kind
    raise _NotConstant


_FLOAT = ScalarKind.FLOAT  # a module name: an enum member looked up on its class costs a call


def _cast(v: Value, kind: ScalarKind) -> Value:
    if kind is _FLOAT:  # the commonest, tested first
        f = float(v)
        # an integer float32 holds exactly (every literal counter, bound and step of a counting
        # loop) is its own float32: no round trip through bytes
        return f if f.is_integer() and -_EXACT <= f <= _EXACT else _f32(f)
    if kind is _BOOL:
        return bool(v)
    if kind is _INT:
        if isinstance(v, float) and not math.isfinite(v):
            raise _NotConstant
        return _i32(int(v))
    if kind is _UINT:
        if isinstance(v, float) and not math.isfinite(v):
            raise _NotConstant
        return int(v) % 2**32
    return _f32(float(v))


def _truthy(v: Value) -> bool:
    return bool(v)


def _eval(e: ir.Expr, state: dict, known: _Known, depth: int = 0) -> Value:
    """A scalar expression over constants, the simulated counters and the single definitions of
    `known`; else _NotConstant."""
    ty = e.type  # `_kind(e)`, written out: asked of every operand of every step of a simulation
    c = type(ty)
    if c is ScalarType or (c is VectorType and ty.size == 1):
        kind = ty.kind
    else:
        raise _NotConstant
    if depth > 64:  # definitions of definitions: far deeper than any real shader's
        raise _NotConstant
    t = type(e)  # compared by identity below: cheaper than a chain of isinstance calls
    if t is ir.Const and len(e.value) == 1:
        return _cast(e.value[0], kind)
    if t is ir.VarRef:
        value = state.get(e.var)
        if value is None and (found := known.definition(e.var)) is not None:
            value = _value(found[0], state, found[1], depth + 1)
        if isinstance(value, tuple) and len(value) == 1:
            value = value[0]
        if value is not None and not isinstance(value, tuple):
            return _cast(value, kind)
    elif t is ir.Convert and e.mode is not _SPLAT:
        if e.mode is _KIND or isinstance(e.operand.type, ScalarType):
            return _cast(_eval(e.operand, state, known, depth + 1), kind)
        return _cast(_value(e.operand, state, known, depth + 1)[0], kind)  # float4 -> float: the first
    elif t is ir.Swizzle and len(e.components) == 1:
        vector = _value(e.base, state, known, depth + 1)
        if e.components[0] < len(vector):
            return _cast(vector[e.components[0]], kind)
    elif t is ir.Unary:
        v = _eval(e.operand, state, known, depth + 1)
        if e.op == "-":
            return _cast(-v, kind)
        if e.op == "!":
            return not v
        if e.op == "+":
            return v
    elif t is ir.Binary:
        a, b = _eval(e.left, state, known, depth + 1), _eval(e.right, state, known, depth + 1)
        return _binary(e.op, a, b, _kind(e.left), kind)
    elif t is ir.Select:
        c = _eval(e.condition, state, known, depth + 1)
        return _eval(e.if_true if _truthy(c) else e.if_false, state, known, depth + 1)
    elif t is ir.IntrinsicCall and e.name in _INTRINSICS and not e.out_args:
        args = [_eval(a, state, known, depth + 1) for a in e.args]
        return _cast(_INTRINSICS[e.name](*args), kind)
    folded = fold(e)  # `const` locals, constant arrays and what else consteval folds
    if folded is not None and len(folded) == 1 and isinstance(folded[0], _NUMBERS):
        return _cast(folded[0], kind)
    raise _NotConstant


def _value(e: ir.Expr, state: dict, known: _Known, depth: int) -> tuple[Value, ...]:
    """A scalar or vector value as components: `float2 size = float2(3, 4); ... i < size.x`."""
    if depth > 64:
        raise _NotConstant
    t = e.type
    if isinstance(t, ScalarType) or (isinstance(t, VectorType) and t.size == 1):
        return (_eval(e, state, known, depth),)
    if isinstance(e, ir.VarRef):
        value = state.get(e.var)
        if isinstance(value, tuple):
            return value
        if value is None and (found := known.definition(e.var)) is not None:
            return _value(found[0], state, found[1], depth + 1)
    elif isinstance(e, ir.Construct) and isinstance(t, VectorType):
        parts = [c for a in e.args for c in _value(a, state, known, depth + 1)]
        return tuple(_cast(c, t.kind) for c in parts)
    elif isinstance(e, ir.Convert) and e.mode is _SPLAT and isinstance(t, VectorType):
        return (_cast(_eval(e.operand, state, known, depth + 1), t.kind),) * t.size
    folded = fold(e)
    if folded is None or not all(isinstance(v, _NUMBERS) for v in folded):
        raise _NotConstant
    return folded


_INTRINSICS = {
    "min": min, "max": max, "abs": abs, "floor": math.floor, "ceil": math.ceil, "trunc": math.trunc,
    "round": lambda x: math.floor(x + 0.5), "clamp": lambda x, lo, hi: min(max(x, lo), hi),
}


_COMPARISONS = {"<": operator.lt, ">": operator.gt, "<=": operator.le, ">=": operator.ge, "==": operator.eq,
                "!=": operator.ne}


def _binary(op: str, a: Value, b: Value, operand_kind: ScalarKind, kind: ScalarKind) -> Value:
    compare = _COMPARISONS.get(op)
    if compare is not None:
        return compare(a, b)
    if op == "&&":
        return bool(a) and bool(b)
    if op == "||":
        return bool(a) or bool(b)
    if op in ("+", "-", "*"):
        result = a + b if op == "+" else a - b if op == "-" else a * b
        return _cast(result, kind)
    if op in ("/", "%"):
        if b == 0:
            raise _NotConstant
        if operand_kind.is_float:
            q = a / b
            return _cast(q if op == "/" else a - b * math.trunc(q), kind)
        q = abs(int(a)) // abs(int(b)) * (1 if (a < 0) == (b < 0) else -1)
        return _cast(q if op == "/" else int(a) - int(b) * q, kind)
    raise _NotConstant
