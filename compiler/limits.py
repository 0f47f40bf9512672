"""Shader-model resource limits: how many D3D9 instruction slots fxc would need for a shader.

We have no fxc, and fxc fails ps_2_0 shaders past the shader model's limits (X5608: more than
64 arithmetic slots, X5609: more than 32 texture slots, more than 4 levels of dependent texture
reads, 12 temporaries, 32 constant registers). `estimate` walks the checked IR once, the way fxc
would lay it out as D3D9 assembly, and gives the counts as data; `check_limits` turns counts past
the profile's limits into warnings (estimates are never errors). docs/limits.md is the cost model.

The model, in short (limits_costs.py has the per-intrinsic table):
- arithmetic instructions are 4-wide: one slot per instruction whatever the vector width, one per
  row for matrices; `a * b + c` is one `mad`; negation, swizzles and `saturate` of a computed value
  are free modifiers; compile-time constant subexpressions fold away (locals holding constants,
  loop counters of unrolled loops included); uniform-only math is counted (WPF has no preshader);
- rcp, rsq, exp, log and sincos are scalar: one instruction per component (division is an rcp per
  component of the divisor and a mul, sqrt is rsq + rcp, sin is range reduction + 8-slot sincos);
- every texture read is one texture slot (`clip`/`discard` are texkill, a texture instruction);
  its dependent level is D3D's order + 1: 1 at an interpolated coordinate, 2 at a computed one,
  one more than the read its coordinate comes from past that (ps_2_0: at most 4);
- ps_2_0 has no flow control: loops unroll (trip counts from `loops.loop_bounds`), `if` runs both
  sides and merges each written variable with a `cmp`; ps_3_0 keeps loops (body once plus
  rep/endrep, the executed count multiplies by the trips) and `[branch]`/large ifs;
- ps_2_0 writes oC0 with a final `mov`; ps_3_0 writes it from the last arithmetic instruction.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import NamedTuple

from . import ir
from .consteval import fold, is_literal_one, is_literal_zero
from .diagnostics import Diagnostics
from .front.check import register_count
from .ir_walk import node_list, nodes
from .limits_costs import (
    VECTOR_INTRINSICS,
    determinant_slots,
    dot_slots,
    intrinsic_slots,
    pow_slots,
    vector_slots,
)
from .loops import loop_bounds
from .source import Span
from .types import (
    ArrayType,
    MatrixType,
    ScalarKind,
    ScalarType,
    StructType,
    Type,
    VectorType,
    VoidType,
    component_count,
)

HEAVIEST_LINES = 8
MAX_DEPTH_PASSES = 6  # extra walks of a loop body to see dependent reads deepen per iteration
# The walk stops once the entry point has certainly this many slots: fxc fails at 512 and the
# driver refuses at twice that (X5608), so the rest of the count changes no verdict, and counting
# the rest of a megabyte shader statement by statement took most of a second (issue 11).
WALK_CAP = 4 * 512


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class Limits:
    """A profile's limits; None where the profile has none."""

    arithmetic: int | None
    texture: int | None
    slots: int | None  # arithmetic + texture, for profiles that only limit the sum
    dependent_depth: int | None
    temporaries: int
    constants: int
    executed: int | None


PS_2_0_LIMITS = Limits(arithmetic=64, texture=32, slots=None, dependent_depth=4, temporaries=12,
                       constants=32, executed=None)
PS_3_0_LIMITS = Limits(arithmetic=None, texture=None, slots=512, dependent_depth=None, temporaries=32,
                       constants=224, executed=65535)


def limits_for(profile: str) -> Limits:
    return PS_3_0_LIMITS if profile.startswith("ps_3") else PS_2_0_LIMITS


@dataclass(frozen=True)
class SlotEstimate:
    """Estimated D3D9 resources of one shader (its entry point and everything it calls)."""

    profile: str
    arithmetic: int  # arithmetic instruction slots
    texture: int  # texture instruction slots (texld*, texkill)
    dependent_depth: int  # deepest dependent-read level: 1 at t#, 2 at computed coordinates, ...
    temporaries: int  # r# registers, roughly
    constants: int  # c# registers: the uniforms used plus the literals fxc `def`s
    executed: int  # instructions executed per pixel (ps_3_0 loops count every iteration)
    executed_bounded: bool  # False: a ps_3_0 loop has no static trip count, `executed` counts it once
    functions: tuple[tuple[str, int], ...]  # (function, slots of one inlined call), entry first
    heaviest: tuple[tuple[Span, int], ...]  # the costliest source lines (whole-line spans), costliest first
    # False: the walk stopped past WALK_CAP slots; every figure is then a lower bound, of the code
    # before the statement where it stopped
    complete: bool = True

    @property
    def slots(self) -> int:
        return self.arithmetic + self.texture


def estimate(module: ir.Module, bounds: dict[Loop, int | None] | None = None) -> SlotEstimate:
    """The estimated instruction slots, dependent-read depth, temporaries and constants of `module`.

    `bounds`: `loops.loop_bounds(module)` when the caller has it already (else it is computed)."""
    try:
        return _Estimator(module, bounds).run()
    except RecursionError:  # an expression nested thousands deep: count its nodes instead
        return _rough(module)


def check_limits(module: ir.Module, diags: Diagnostics,
                 bounds: dict[Loop, int | None] | None = None) -> SlotEstimate:
    """`estimate`, plus a warning for each estimate past the profile's limit (never an error)."""
    est = estimate(module, bounds)
    lim = limits_for(module.profile)
    span = module.entry.span if module.entry is not None else None
    least = "" if est.complete else "at least "
    notes = tuple((f"about {n} instruction slots on this line", s) for s, n in est.heaviest[:3])
    p = module.profile
    bigger = "" if p.startswith("ps_3") else "; target ps_3_0 (WPF 4+, not Silverlight) for more room"
    if lim.arithmetic is not None and est.arithmetic > lim.arithmetic:
        diags.warning("SZ5608", f"estimated {least}{est.arithmetic} arithmetic instruction slots, more than the "
                      f"{lim.arithmetic} {p} allows (fxc would fail with X5608){bigger}", span, *notes)
    if lim.texture is not None and est.texture > lim.texture:
        diags.warning("SZ5609", f"estimated {least}{est.texture} texture instruction slots, more than the "
                      f"{lim.texture} {p} allows (fxc would fail with X5609){bigger}", span, *notes)
    if lim.slots is not None and est.slots > lim.slots:
        diags.warning("SZ5608", f"estimated {least}{est.slots} instruction slots, more than the {lim.slots} "
                      f"{p} guarantees (fxc would fail with X5608)", span, *notes)
    if lim.dependent_depth is not None and est.dependent_depth > lim.dependent_depth:
        diags.warning("SZ5610", f"estimated {least}{est.dependent_depth} levels of dependent texture reads, more "
                      f"than the {lim.dependent_depth} {p} allows{bigger}", span)
    if est.temporaries > lim.temporaries:
        diags.warning("SZ5611", f"estimated {least}{est.temporaries} temporary registers, more than the "
                      f"{lim.temporaries} {p} has{bigger}", span)
    if est.constants > lim.constants:
        diags.warning("SZ5612", f"estimated {least}{est.constants} constant registers (uniforms and literals), "
                      f"more than the {lim.constants} {p} has{bigger}", span)
    if lim.executed is not None and est.executed > lim.executed:
        diags.warning("SZ5613", f"estimated {least}{est.executed} instructions executed per pixel, more than "
                      f"the {lim.executed} {p} allows", span)
    return est


# --------------------------------------------------------------------------- bookkeeping
class _Val(NamedTuple):
    """What the walk knows of an expression's value."""

    const: bool  # a compile-time constant: fxc folds it (a `def`), no instruction
    depth: int  # dependent-read depth of the deepest texture read it comes from
    fresh: bool  # made by an arithmetic instruction of its own (a modifier or write mask can attach)


CONST = _Val(True, 0, False)
REG = _Val(False, 0, False)
# the runtime values of the shallow depths, made once: a NamedTuple's constructor is a Python
# function, and the walk makes a value for nearly every node
_SHARED_DEPTHS = 16
_STALE = tuple(_Val(False, d, False) for d in range(_SHARED_DEPTHS))
_FRESH = tuple(_Val(False, d, True) for d in range(_SHARED_DEPTHS))


def _runtime(depth: int, fresh: bool) -> _Val:
    """A value computed at run time, of that dependent-read depth (made by an instruction of its own: fresh)."""
    if depth < _SHARED_DEPTHS:
        return _FRESH[depth] if fresh else _STALE[depth]
    return _Val(False, depth, fresh)


class _Tally:
    """Slots of one piece of code: static (as laid out) and executed, and which span each came from.

    The spans are keyed by their ids (the estimator keeps the objects): a Span hashes through a
    Python-level __hash__, and every instruction and every merge of a tally looked one up."""

    __slots__ = ("arith", "tex", "dyn", "spans")

    def __init__(self) -> None:
        self.arith = 0
        self.tex = 0
        self.dyn = 0
        self.spans: dict[int, int] = {}  # id of a span -> slots

    def add(self, other: _Tally) -> None:
        """`merge(other)`, without its multiplications: once per assignment statement."""
        self.arith += other.arith
        self.tex += other.tex
        self.dyn += other.dyn
        spans = self.spans
        for key, n in other.spans.items():
            spans[key] = spans.get(key, 0) + n

    def merge(self, other: _Tally, times: int = 1, dyn_times: int | None = None) -> None:
        self.arith += other.arith * times
        self.tex += other.tex * times
        self.dyn += other.dyn * (times if dyn_times is None else dyn_times)
        for key, n in other.spans.items():
            self.spans[key] = self.spans.get(key, 0) + n * times


class _Def(_Tally):
    """One assignment statement of the entry point outside loops, for dead-code elimination: it
    costs nothing in the end unless a live statement reads what it wrote, directly or through
    other assignments (fxc drops dead code). It is the tally of its own slots (one object per
    assignment, not two: the walk makes one for nearly every statement)."""

    __slots__ = ("var", "whole", "outer", "deps", "root", "live", "known")

    def __init__(self, var: ir.Variable, whole: bool) -> None:
        self.arith = self.tex = self.dyn = 0
        self.spans = {}
        self.var = var
        self.whole = whole
        self.outer: _Tally | None = None  # the tally it stands in for while evaluated
        self.deps: list[_Def] = []  # assignments whose values this one read
        self.root = False  # read by something that is not an assignment: an output, a condition...
        self.live = False  # found by drop_dead: a root, or read by a live assignment
        self.known = False  # found live during the walk already (its slots count toward WALK_CAP)


class _Frame:
    """One function being inlined: what its returns give."""

    __slots__ = ("is_entry", "result", "span")

    def __init__(self, is_entry: bool) -> None:
        self.is_entry = is_entry
        self.result: _Val | None = None
        self.span: Span | None = None  # of the last return


class _PastCap(Exception):
    """The entry point has more than WALK_CAP slots for certain: the walk stops (`run`)."""


_MISSING = object()
_RETURN = ir.Variable("<return>", ScalarType(ScalarKind.FLOAT), ir.VarKind.LOCAL)  # merges of returns
_COMPARE = frozenset(("<", ">", "<=", ">="))
_EQUALITY = frozenset(("==", "!="))
_TEMP_KINDS = (ir.VarKind.LOCAL, ir.VarKind.STATIC_LOCAL, ir.VarKind.STATIC_GLOBAL)
_READ_ONLY_KINDS = (ir.VarKind.UNIFORM, ir.VarKind.CONST_GLOBAL)
_DEF_KINDS = (ir.VarKind.LOCAL, ir.VarKind.STATIC_LOCAL)  # assignments dead-code elimination judges
_SELECTIONS = (ir.Swizzle, ir.MatrixElements, ir.Member, ir.Index)
_RAW_SHAPES = frozenset((ir.VarRef, ir.Swizzle, ir.Member, ir.Convert))  # what `_is_raw` can accept
Loop = ir.For | ir.While | ir.DoWhile


# --------------------------------------------------------------------------- the walk
class _Estimator:
    def __init__(self, module: ir.Module, bounds: dict[Loop, int | None] | None) -> None:
        self.module = module
        self.sm = 3 if module.profile.startswith("ps_3") else 2
        self.bounds = loop_bounds(module) if bounds is None else bounds
        self.tally = self.root_tally = _Tally()
        self.span_of: dict[int, Span] = {}  # id -> span, of every span a tally counts slots of
        self.const_vars: set[ir.Variable] = {
            v for v in module.globals
            if v.kind is ir.VarKind.STATIC_GLOBAL and (v.initializer is None or isinstance(v.initializer, ir.Const))
        }
        self.depth: dict[ir.Variable, int] = {}
        # every change of `depth` while inside a loop, as (variable, value before, or _MISSING): a
        # loop compares the depths after a pass with those before through the variables changed
        # (a copy of every depth per loop made n loops after n declarations cost n**2)
        self.depth_log: list[tuple[ir.Variable, object]] = []
        # the same, of `depth` and of membership in `const_vars`, while inside a branch: an `if`
        # sets the depths back for its else side and asks which variables were constants before
        # it through what changed (a copy of every depth and constant per `if` made n ifs after
        # n declarations cost n**2)
        self.depth_undo: list[tuple[ir.Variable, object]] = []
        self.const_undo: list[tuple[ir.Variable, bool]] = []
        entry = module.entry
        self.raw_vars: set[ir.Variable] = {  # hold an interpolated input as it comes
            p for p in (entry.params if entry is not None else []) if p.direction is ir.Direction.IN
        }
        self.computed: set[ir.Variable] = set()  # last written whole by an instruction of its own
        self.zeros: set[ir.Variable] = set()  # known to hold zero (`float4 sum = 0;`): `sum + x` is x
        self.max_depth = 0
        self.memo: dict[tuple, tuple[_Tally, _Val, list[_Val]]] = {}
        self.calling: set[ir.Function] = set()
        self.frames: list[_Frame] = []
        self.counting = True  # False on extra walks that only follow dependent depths
        self.time = 0
        self.intervals: dict[ir.Variable, list[int]] = {}
        # variables whose interval end moved, in order, while inside a loop: a loop extends only
        # those touched since it began (scanning every interval per loop made n loops after n
        # declarations cost n**2)
        self.touched: list[ir.Variable] = []
        self.writes: list[ir.Variable] | None = None  # variables written, while an `if` listens
        self.literals: set[float] = set()
        self.folded: dict[int, int] = {}  # id of a folded expression -> components fxc must `def`
        self.mult = 1  # product of the trip counts of the unrolled loops around
        self.uniforms: set[ir.Variable] = set()
        self.fn_slots: dict[str, int] = {}
        self.bounded = True
        self.versions: dict[ir.Variable, int] = {}  # writes so far: keys of expressions over them
        self.keys: dict[int, object] = {}  # id(expr) -> its key, for the current versions
        self.interned: dict[tuple, int] = {}  # (operation, operand keys) -> its key
        self.type_numbers: dict[Type, int] = {}  # the literals' types, numbered for their keys
        self.type_ids: dict[int, int] = {}  # id of a type object -> its number
        # key -> (value of an expression already computed, the assignment that computed it)
        self.seen: dict[object, tuple[_Val, _Def | None]] = {}
        self.purity: dict[ir.Function, bool] = {}
        self.loop_depth = 0
        self.branch_depth = 0
        self.defs: list[_Def] = []
        self.pending: dict[ir.Variable, _Def] = {}  # var -> the assignment (or join of them) a read would see
        self.ctx_def: _Def | None = None  # the assignment being evaluated
        # slots of finished assignments not (yet) known to be live: the tally less these is what
        # dead-code elimination cannot take back, the count WALK_CAP is compared with
        self.unsure = 0
        self.complete = True
        # ids of the top-level assignments `_certainly_live` finds feeding the return, found only
        # once the tally, dead code included, passes WALK_CAP (a chain of assignments is known to
        # be live only at its end); until then each walked one's id -> its (non-constant) _Def
        self.claims: set[int] | None = None
        self.top_defs: dict[int, _Def] = {}

    # ------------------------------------------------------------------ driver
    def run(self) -> SlotEstimate:
        entry = self.module.entry
        if entry is not None and entry.body is not None:
            frame = _Frame(True)
            self.frames.append(frame)
            self.calling.add(entry)
            try:
                self.stmt(entry.body)
            except _PastCap:
                self.complete = False
            self.drop_dead()
            # ps_2_0 writes oC#/oDepth only with mov (once, after the flattened returns merge);
            # ps_3_0 aims the last instruction at them, unless the value was not computed.
            result = frame.result
            returns = result is not None and not isinstance(entry.return_type, VoidType)
            if returns and (self.sm < 3 or not result.fresh):
                self.emit(_output_registers(entry.return_type), 0, frame.span)
            outs = [p for p in entry.params if p.direction is not ir.Direction.IN]
            if outs and self.sm < 3:
                self.emit(len(outs), 0, entry.span)
            self.fn_slots = {entry.name: self.tally.arith + self.tally.tex, **self.fn_slots}
        t = self.tally
        uniform_regs = sum(register_count(v.type, "c") for v in self.uniforms
                           if v.register is not None and v.register.kind == "c")
        literal_regs = math.ceil((len(self.literals) + sum(self.folded.values())) / 4)
        return SlotEstimate(
            profile=self.module.profile,
            arithmetic=t.arith,
            texture=t.tex,
            dependent_depth=self.max_depth,
            temporaries=self._temporaries(),
            constants=uniform_regs + literal_regs,
            executed=t.dyn,
            executed_bounded=self.bounded,
            functions=tuple(self.fn_slots.items()),
            heaviest=_heaviest(t.spans, self.span_of),
            complete=self.complete,
        )

    def emit(self, arith: int, tex: int, span: Span | None) -> None:
        if arith or tex:  # into the tally here, not through a method of it: once per instruction
            t = self.tally
            t.arith += arith
            t.tex += tex
            t.dyn += arith + tex
            if span is not None:
                key = id(span)
                self.span_of[key] = span
                t.spans[key] = t.spans.get(key, 0) + arith + tex

    # ------------------------------------------------------------------ variables
    def write(self, var: ir.Variable | None, v: _Val, whole: bool, span: Span | None = None,
              zero: bool = False) -> None:
        if var is None or var.kind in _READ_ONLY_KINDS:
            return
        if zero and whole:
            self.zeros.add(var)
        else:
            self.zeros.discard(var)
        if self.writes is not None:
            self.writes.append(var)
        versions = self.versions
        version = versions.get(var, 0)
        versions[var] = version + 1
        self.keys.clear()
        self.raw_vars.discard(var)
        if v.const and (whole or var in self.const_vars):
            self.make_const(var, True)
        else:
            if not whole and not v.fresh and version:
                # a partial write of a register or constant is a mov, unless it is the first
                # write: then the variable can live in that register (`o.a = c.a; o.rgb = ...`)
                self.emit(1, 0, span)
            if self.branch_depth:
                self.make_const(var, False)
            else:  # `make_const` without its call: nothing to log outside branches
                self.const_vars.discard(var)
            if self.counting and var.kind in _TEMP_KINDS:
                iv = self.intervals.get(var)
                if iv is None:
                    self.intervals[var] = [self.time, self.time]
                else:
                    iv[1] = self.time
                if self.loop_depth:
                    self.touched.append(var)
        if whole and v.fresh:
            self.computed.add(var)  # fxc can aim that instruction where the value is wanted
        elif whole:
            self.computed.discard(var)
        d = v.depth if whole else max(v.depth, self.depth.get(var, 0))
        if self.loop_depth or self.branch_depth:
            self.set_depth(var, d)
        else:  # `set_depth` without its call: nothing to log outside loops and branches
            self.depth[var] = d

    def set_depth(self, var: ir.Variable, d: int) -> None:
        if self.loop_depth:
            self.depth_log.append((var, self.depth.get(var, _MISSING)))
        if self.branch_depth:
            self.depth_undo.append((var, self.depth.get(var, _MISSING)))
        self.depth[var] = d

    def make_const(self, var: ir.Variable, const: bool) -> None:
        """Add `var` to the constants or take it out (logged inside a branch)."""
        if self.branch_depth:
            self.const_undo.append((var, var in self.const_vars))
        if const:
            self.const_vars.add(var)
        else:
            self.const_vars.discard(var)

    def rewind_depths(self, mark: int) -> dict[ir.Variable, object]:
        """Set the depths back to what they were at `mark` of `depth_undo`; gives the values (or
        _MISSING) that the variables changed since had."""
        first: dict[ir.Variable, object] = {}
        for var, old in self.depth_undo[mark:]:
            first.setdefault(var, old)
        depth = self.depth
        now = {var: depth.get(var, _MISSING) for var in first}
        for var, old in first.items():
            if old is _MISSING:
                depth.pop(var, None)
            else:
                depth[var] = old
        return now

    def depth_state(self) -> tuple[int, int]:
        """What `depth_changed` compares with: the deepest read so far and the log's length."""
        return self.max_depth, len(self.depth_log)

    def depth_changed(self, state: tuple[int, int]) -> bool:
        """Whether the depths differ from those at `state` (a variable set back as it was is not a change)."""
        max_depth, mark = state
        if self.max_depth != max_depth:
            return True
        first: dict[ir.Variable, object] = {}
        for var, old in self.depth_log[mark:]:
            first.setdefault(var, old)
        depth = self.depth
        return any(depth.get(var, _MISSING) != old for var, old in first.items())

    def read(self, var: ir.Variable) -> _Val:
        kind = var.kind
        if kind is ir.VarKind.CONST_GLOBAL or var in self.const_vars:
            return CONST
        if kind is ir.VarKind.UNIFORM:
            self.uniforms.add(var)
            return REG
        if self.counting:
            iv = self.intervals.get(var)
            if iv is not None:
                iv[1] = self.time
                if self.loop_depth:
                    self.touched.append(var)
        d = self.pending.get(var)
        if d is not None:
            self._uses(d)
        depth = self.depth.get(var, 0)
        if depth < _SHARED_DEPTHS:  # `_runtime` without its call: a read is the commonest node
            return _FRESH[depth] if var in self.computed else _STALE[depth]
        return _Val(False, depth, var in self.computed)

    def _uses(self, d: _Def) -> None:
        ctx = self.ctx_def
        if ctx is None:
            d.root = True
            if not d.known:
                self._known_live(d)
        else:
            ctx.deps.append(d)

    def _known_live(self, d: _Def) -> None:
        """A finished assignment found live (a root reads it): it and what it read are certain."""
        stack = [d]
        while stack:
            d = stack.pop()
            if not d.known:
                d.known = True
                self.unsure -= d.arith + d.tex
                stack.extend(d.deps)

    # ------------------------------------------------------------------ dead code
    def open_def(self, var: ir.Variable | None, whole: bool, value: ir.Expr) -> _Def | None:
        """Start tracking an assignment statement, if it is one dead-code elimination can judge."""
        if (var is None or var.kind not in _DEF_KINDS or not self.counting
                or self.loop_depth or len(self.frames) != 1 or self.ctx_def is not None):
            return None
        d = _Def(var, whole)
        # Asked before the value is evaluated, whose key the evaluation then finds made (after the
        # write every key is dropped, and asking then built the value's key a second time).
        if self.key(value) is None:
            d.root = True  # a call or a nested assignment: keep it
        self.ctx_def = d
        d.outer, self.tally = self.tally, d  # set back in close_def
        return d

    def close_def(self, d: _Def | None) -> None:
        if d is None:
            return
        self.ctx_def = None
        outer = self.tally = d.outer
        d.outer = None
        outer.add(d)
        seen = None if d.whole and not self.branch_depth else self.pending.get(d.var)  # in a branch, the old value may survive
        if seen is not None:
            # One join standing for both, so a read depends on one node, not on every
            # assignment of every branch before it (n `if`s in a row cost n**2 otherwise).
            join = _Def(d.var, False)
            join.deps = [seen, d]
            self.pending[d.var] = join
            self.defs.append(join)  # costs nothing; read by a non-assignment, it is a root
        else:
            self.pending[d.var] = d
        self.defs.append(d)
        self.unsure += d.arith + d.tex
        if d.root:
            self._known_live(d)

    def drop_dead(self) -> None:
        # a stopped walk never saw the reads that make its claimed assignments live: they are roots
        stack = [d for d in self.defs if d.root or (d.known and not self.complete)]
        while stack:
            d = stack.pop()
            if not d.live:
                d.live = True
                stack.extend(d.deps)
        t = self.tally
        spans = t.spans
        kept: set[ir.Variable] = set()
        dropped: set[ir.Variable] = set()
        for d in self.defs:
            if d.live:
                kept.add(d.var)
                continue
            dropped.add(d.var)
            t.arith -= d.arith
            t.tex -= d.tex
            t.dyn -= d.dyn
            for key, n in d.spans.items():
                spans[key] = spans.get(key, 0) - n
        for var in dropped - kept:  # no live assignment: no register
            self.intervals.pop(var, None)

    def literal(self, e: ir.Expr) -> None:
        """A constant operand of a runtime instruction: fxc puts it in a `def` register."""
        while type(e) is ir.Convert:
            e = e.operand
        if type(e) is ir.Const:
            self.literals.update(map(float, e.value))
        elif type(e) is ir.Construct:
            for a in e.args:
                self.literal(a)
        else:  # folded: it may differ per unrolled iteration (a loop counter in it)
            self.folded[id(e)] = max(self.folded.get(id(e), 0), _components(e.type) * self.mult)

    def is_zero(self, e: ir.Expr, v: _Val) -> bool:
        """Whether `e` (of value `v`) is known to be zero: a literal (a constant), or a variable set to one."""
        return (v.const and is_literal_zero(e)) or (type(e) is ir.VarRef and e.var in self.zeros)

    # ------------------------------------------------------------------ statements
    def stmt(self, s: ir.Stmt) -> None:
        if self.counting:
            self.time += 1
        handler = _STMTS.get(type(s))
        if handler is not None:
            handler(self, s)

    def s_block(self, s: ir.Block) -> None:
        root = self.root_tally
        for inner in s.body:
            t = self.tally
            # before a statement of the entry point itself (not in a branch, loop, call or assignment)
            if t is root and t.arith + t.tex > WALK_CAP:
                if self.claims is None:
                    self._claim()
                if t.arith + t.tex - self.unsure > WALK_CAP:
                    raise _PastCap
            self.stmt(inner)

    def _claim(self) -> None:
        """The assignments certain to feed the entry point's return count from now on, those
        walked already included."""
        entry = self.module.entry
        self.claims = _certainly_live(entry.body) if entry is not None and entry.body is not None else set()
        for key, d in self.top_defs.items():
            if key in self.claims:
                self._known_live(d)
        self.top_defs.clear()

    def _top_def(self, s: ir.Stmt, d: _Def | None, v: _Val) -> None:
        """After an assignment statement: one `_certainly_live` may claim (not a constant: a read
        of a constant depends on no assignment)."""
        if d is None or v.const or self.tally is not self.root_tally:
            return
        if self.claims is None:
            self.top_defs[id(s)] = d
        elif id(s) in self.claims:
            self._known_live(d)

    def s_declare(self, s: ir.Declare) -> None:
        if s.init is None:
            self.make_const(s.var, True)  # fxc zero-initialises: a constant until written
            self.zeros.add(s.var)
            return
        d = self.open_def(s.var, True, s.init)
        v = self.expr(s.init)
        self.write(s.var, v, True, s.span, v.const and is_literal_zero(s.init))  # a literal is a constant
        if type(s.init) in _RAW_SHAPES and self._is_raw(s.init):
            self.raw_vars.add(s.var)  # a copy of the input: fxc reads t# itself
        self.close_def(d)
        self._top_def(s, d, v)

    def s_expr(self, s: ir.ExprStmt) -> None:
        e = s.expr
        if type(e) is ir.Assign and not e.yields_old:
            target = e.target
            whole = type(target) is ir.VarRef
            d = self.open_def(target.var if whole else _root(target), whole, e.value)
            v = self.e_assign(e)  # what `expr` would call
            self.close_def(d)
            self._top_def(s, d, v)
            return
        self.expr(e)

    def s_return(self, s: ir.Return) -> None:
        frame = self.frames[-1]
        v = self.expr(s.value) if s.value is not None else CONST
        if self.writes is not None:
            self.writes.append(_RETURN)
        r = frame.result
        frame.result = v if r is None else _Val(r.const and v.const, max(r.depth, v.depth), r.fresh and v.fresh)
        frame.span = s.span

    def s_discard(self, s: ir.Discard) -> None:
        self.emit(1, 1, s.span)  # a negative value, then texkill

    def s_break(self, s: ir.Stmt) -> None:
        if self.loop_depth and self.mult == 1:  # in a kept ps_3_0 loop (unrolled ones flatten it)
            self.emit(1, 0, s.span)

    def s_if(self, s: ir.If) -> None:
        cond_val, compare, sub = self.condition(s.condition, s.span, emit=False)
        if cond_val.const:
            known = fold(s.condition)
            if known is not None:
                chosen = s.then if known[0] else s.otherwise
                if chosen is not None:
                    self.stmt(chosen)
                return
        depth_mark, const_mark = len(self.depth_undo), len(self.const_undo)
        outer_writes, self.writes = self.writes, []
        outer_tally = self.tally
        first_def = len(self.defs)
        then_tally = self.tally = _Tally()
        self.branch_depth += 1
        self.stmt(s.then)
        else_tally = self.tally = _Tally()
        then_depths: dict[ir.Variable, object] = {}  # what the then side left that may differ
        if s.otherwise is not None:  # the else side starts from the depths before the if
            then_depths = self.rewind_depths(depth_mark)
            else_mark = len(self.depth_undo)
            self.stmt(s.otherwise)
            for var, old in self.depth_undo[else_mark:]:
                then_depths.setdefault(var, old)  # left as it was by the then side
        self.branch_depth -= 1
        was_const: dict[ir.Variable, bool] = {}  # of the variables the branches changed
        for var, const in self.const_undo[const_mark:]:
            was_const.setdefault(var, const)
        if not self.branch_depth:  # no enclosing branch sets these back
            self.depth_undo.clear()
            self.const_undo.clear()
        for var, d in then_depths.items():  # the deeper side wins
            if d is not _MISSING and d > self.depth.get(var, 0):
                self.set_depth(var, d)
        self.tally = outer_tally
        written, self.writes = self.writes, outer_writes
        if outer_writes is not None:
            outer_writes.extend(written)
        if cond_val.const:  # a constant we could not fold: one side runs, say the dearer
            self.tally.merge(max(then_tally, else_tally, key=lambda t: t.arith + t.tex))
            for d in self.defs[first_def:]:
                d.root = True  # its tally may be the side left out: never subtract it
                self._known_live(d)
            return
        changed = set(written)
        for var in changed:
            before = was_const.get(var, var in self.const_vars)
            self.make_const(var, False)
            if before:
                self.write(var, REG, True, s.span)
            self.computed.add(var)  # the merging cmp (or the branch) computed it
        if self._branches(s, then_tally, else_tally):
            self.emit(3, 0, s.span)  # if_comp (setp/if for other conditions)
            self.tally.merge(then_tally, 1, 1)
            self.tally.merge(else_tally, 1, 0)
            self.tally.dyn += max(else_tally.dyn - then_tally.dyn, 0)  # the dearer side runs
            self.emit(1 + (s.otherwise is not None), 0, s.span)  # (else,) endif
            return
        self.emit(sub, 0, s.condition.span or s.span)
        self.tally.add(then_tally)
        self.tally.add(else_tally)
        per_var = 2 if compare in _EQUALITY else 1
        merges = sum(_register_rows(v.type) for v in changed)
        self.emit(merges * per_var, 0, s.span)  # one cmp per register the branches wrote

    def _branches(self, s: ir.If, then_tally: _Tally, else_tally: _Tally) -> bool:
        """Whether fxc keeps a real branch: ps_3_0 only; `[branch]`, or big sides without texture reads."""
        if self.sm < 3 or "flatten" in s.attributes:
            return False
        if "branch" in s.attributes:
            return True
        big = then_tally.arith + else_tally.arith >= 8
        return big and then_tally.tex == 0 and else_tally.tex == 0

    def condition(self, e: ir.Expr, span: Span | None, emit: bool = True) -> tuple[_Val, str | None, int]:
        """A condition feeding cmp: a comparison costs only the subtraction that cmp tests against
        zero (none against a literal zero); if_comp and break_comp compare by themselves.
        Gives (value, comparison operator or None, slots of the subtraction, emitted if `emit`)."""
        if isinstance(e, ir.Binary) and (e.op in _COMPARE or e.op in _EQUALITY):
            left, right = self.expr(e.left), self.expr(e.right)
            if left.const and right.const:
                return CONST, e.op, 0
            for x, v in ((e.left, left), (e.right, right)):
                if v.const:
                    self.literal(x)
            sub = 0 if is_literal_zero(e.left) or is_literal_zero(e.right) else _register_rows(e.left.type)
            if emit:
                self.emit(sub, 0, e.span or span)
            return _runtime(max(left.depth, right.depth), True), e.op, sub
        return self.expr(e), None, 0

    def s_switch(self, s: ir.Switch) -> None:
        sel = self.expr(s.selector)
        if sel.const:
            known = fold(s.selector)
            for case in s.cases:
                if known is not None and (known[0] in case.labels or None in case.labels):
                    for inner in case.body:
                        self.stmt(inner)
                    return
        outer_writes, self.writes = self.writes, []
        self.branch_depth += 1
        # each case starts from the depths before the switch; after it, each variable a case
        # changed has the deepest of the cases' values (the value before counts for the cases
        # that left it alone). Through the log of what each case changed, not a copy of every
        # depth per case (n switches after n declarations cost n**2)
        deepest: dict[ir.Variable, list] = {}  # var -> [deepest value or _MISSING, cases that changed it]
        for case in s.cases:
            mark = len(self.depth_undo)
            self.emit(1, 0, case.span or s.span)  # selector - label
            for inner in case.body:
                self.stmt(inner)
            for var, d in self.rewind_depths(mark).items():  # d: _MISSING where the case dropped it
                seen = deepest.get(var)
                if seen is None:
                    deepest[var] = [d, 1]
                else:
                    if d is not _MISSING:
                        seen[0] = d if seen[0] is _MISSING else max(seen[0], d)
                    seen[1] += 1
        self.branch_depth -= 1
        depth = self.depth
        if not s.cases:
            deepest = {var: [_MISSING, 1] for var in depth}  # no case: no depth survives (as before)
        for var, (d, cases) in deepest.items():
            old = depth.get(var, _MISSING)
            if cases < len(s.cases) and old is not _MISSING:
                d = old if d is _MISSING else max(d, old)
            if d == old:
                continue
            if self.loop_depth:
                self.depth_log.append((var, old))
            if self.branch_depth:
                self.depth_undo.append((var, old))
            if d is _MISSING:
                del depth[var]
            else:
                depth[var] = d
        if not self.branch_depth:  # no enclosing branch sets these back
            self.depth_undo.clear()
            self.const_undo.clear()
        written, self.writes = self.writes, outer_writes
        if outer_writes is not None:
            outer_writes.extend(written)
        for var in set(written):
            self.make_const(var, False)
        merges = sum(_register_rows(v.type) for v in set(written)) * len(s.cases)
        self.emit(merges, 0, s.span)

    def s_loop(self, s: Loop) -> None:
        if isinstance(s, ir.For):
            for init in s.init:
                self.stmt(init)
        trips = self.bounds.get(s)
        unroll = self.sm < 3 or "unroll" in s.attributes or (isinstance(s, ir.For) and s.unroll_count is not None)
        start = self.time
        mark = len(self.touched)
        self.loop_depth += 1
        try:
            if unroll:
                self._unrolled(s, trips if trips is not None else 1)
            else:
                self._kept(s, trips)
        finally:
            self.loop_depth -= 1
        if self.counting:  # values live across iterations live through the whole loop
            # an interval reaching into the loop (end >= start) was touched in it, so is logged
            for var in dict.fromkeys(self.touched[mark:]):
                iv = self.intervals.get(var)
                if iv is not None and iv[0] < start <= iv[1]:
                    iv[1] = self.time
        if not self.loop_depth:
            self.touched.clear()
            self.depth_log.clear()

    def _iteration(self, s: Loop, test: bool) -> None:
        """One pass of the loop; `test`: evaluate the condition (rep needs none; break_comp
        compares by itself, an unrolled counter folds)."""
        if s.condition is not None and not isinstance(s, ir.DoWhile):
            self.condition(s.condition, s.span, emit=test)
        self.stmt(s.body)
        for step in s.step if isinstance(s, ir.For) else ():
            self.expr(step)
        if isinstance(s, ir.DoWhile):
            self.condition(s.condition, s.span, emit=test)

    def _walk_into(self, s: Loop, counting: bool, test: bool = True) -> _Tally:
        outer_tally, outer_counting = self.tally, self.counting
        self.tally, self.counting = _Tally(), counting and outer_counting
        try:
            self._iteration(s, test)
            return self.tally
        finally:
            self.tally, self.counting = outer_tally, outer_counting

    def _unrolled(self, s: Loop, trips: int) -> None:
        """ps_2_0 (and `[unroll]`): every iteration laid out; the counter is a constant in each."""
        if trips <= 0:
            return
        outer_mult = self.mult
        self.mult = outer_mult * trips
        try:
            self.tally.merge(self._walk_into(s, True))  # the first iteration folds most (x = 0 + ...)
            if trips > 1:
                state = self.depth_state()
                self.tally.merge(self._walk_into(s, True), trips - 1)
                if self.depth_changed(state):
                    self._follow_depths(s, trips - 2)
        finally:
            self.mult = outer_mult

    def _kept(self, s: Loop, trips: int | None) -> None:
        """ps_3_0 rep/loop: the body once; executed once per iteration."""
        loop_written: list[ir.Variable] = []
        outer_writes, self.writes = self.writes, loop_written
        self._walk_into(s, False)  # which variables the body changes: they are not constants
        self.writes = outer_writes
        for var in set(loop_written):
            if var in self.const_vars:
                self.write(var, REG, True)
        if trips is None:
            self.bounded = False
        n = trips if trips is not None else 1
        state = self.depth_state()
        body = self._walk_into(s, True, test=False)
        self.emit(5 if trips is not None else 8, 0, s.span)  # rep (3) + endrep (2), or loop, break_comp, endloop
        self.tally.dyn += 2 * (n - 1)  # endrep runs every iteration
        self.tally.merge(body, 1, n)
        if outer_writes is not None:
            outer_writes.extend(loop_written)
        if self.depth_changed(state):
            self._follow_depths(s, n - 1)

    def _follow_depths(self, s: Loop, passes: int) -> None:
        """Dependent reads that deepen every iteration (uv = tex2D(s, uv).xy): walk on, uncounted."""
        for _ in range(min(passes, MAX_DEPTH_PASSES)):
            before = self.depth_state()
            self._walk_into(s, False)
            if not self.depth_changed(before):
                return

    # ------------------------------------------------------------------ expressions
    def expr(self, e: ir.Expr) -> _Val:
        t = type(e)
        if t is ir.Const:  # the leaves, the commonest nodes, without a handler call
            return CONST
        if t is ir.VarRef:
            return self.read(e.var)
        handler = _EXPRS.get(t)
        if handler is None:
            return REG
        if self.counting and t in _CSE_NODES:
            # fxc computes a repeated pure expression once (tex2D(input, uv) written twice is
            # one texld): the same operation on the same variable versions costs nothing again.
            # (`key`, without its call: most keys were made by the statement's `open_def`.)
            keys = self.keys
            k = keys.get(id(e), _MISSING)
            if k is _MISSING:
                k = keys[id(e)] = self._make_key(e, t)
            if k is not None:
                hit = self.seen.get(k)
                if hit is not None:
                    value, made_by = hit
                    if made_by is not None:
                        self._uses(made_by)
                    return value
                v = handler(self, e)
                if not v.const:  # stored not fresh (`_runtime` without its call: once per operation)
                    d = v.depth
                    self.seen[k] = (_STALE[d] if d < _SHARED_DEPTHS else _Val(False, d, False), self.ctx_def)
                return v
        return handler(self, e)

    def key(self, e: ir.Expr) -> object:
        """A structural key of a pure expression over the current variable versions, or None.

        An operation's key is a small int: the number `interned` gave its (operation, operand
        keys), so a key is hashed and compared in constant time however deep its expression
        (nested tuples were hashed whole at every lookup). Leaves are their own flat tuples."""
        t = type(e)
        if t is ir.VarRef:
            return (id(e.var), self.versions.get(e.var, 0))
        if t is ir.Const:
            return self.const_key(e)
        keys = self.keys
        k = keys.get(id(e), _MISSING)
        if k is _MISSING:
            k = keys[id(e)] = self._make_key(e, t)
        return k

    def const_key(self, e: ir.Const) -> tuple:
        """A literal's key: its value and its type's number (a type hashes through a Python
        function; its number is found by the type object's id)."""
        number = self.type_ids.get(id(e.type))
        if number is None:
            number = self.type_ids[id(e.type)] = self.type_numbers.setdefault(e.type, len(self.type_numbers))
        return ("c", e.value, number)

    def _make_key(self, e: ir.Expr, t: type) -> int | None:
        if t is ir.Binary:  # the commonest operation: without the table's call
            out: list[object] = ["b", e.op]
            operands: Iterable[ir.Expr] = (e.left, e.right)
        else:
            parts = _KEY_PARTS.get(t)
            if parts is None or (t is ir.IntrinsicCall and e.out_args) or (t is ir.Call and not self.pure(e.function)):
                return None  # assignments, calls with out parameters: not pure
            out, operands = parts(e)
            if t is ir.IntrinsicCall and e.name in ("sin", "cos"):
                out[1] = "sincos"  # one sincos gives both: sin(a) after cos(a) costs nothing
        keys = self.keys
        for x in operands:
            tx = type(x)
            # the operands' keys as `key` makes them, without a call per operand
            if tx is ir.VarRef:
                out.append((id(x.var), self.versions.get(x.var, 0)))
            elif tx is ir.Const:
                number = self.type_ids.get(id(x.type))
                out.append(("c", x.value, number) if number is not None else self.const_key(x))
            else:
                k = keys.get(id(x), _MISSING)
                if k is _MISSING:
                    k = keys[id(x)] = self._make_key(x, tx)
                if k is None:
                    return None
                out.append(k)
        interned = self.interned
        # one lookup: the parts hash through types and enums, whose hashes are Python functions
        return interned.setdefault(tuple(out), len(interned))

    def pure(self, fn: ir.Function) -> bool:
        known = self.purity.get(fn)
        if known is None:
            known = self.purity[fn] = _pure(fn)
        return known

    def e_select_part(self, e: ir.Swizzle | ir.MatrixElements | ir.Member) -> _Val:
        return self.expr(e.base)

    def e_index(self, e: ir.Index) -> _Val:
        base, index = self.expr(e.base), self.expr(e.index)
        if index.const:
            return base
        t = e.base.type
        root = _root(e.base)
        if isinstance(t, ArrayType):
            uniform = root is not None and root.kind is ir.VarKind.UNIFORM
            n = 1 if uniform and self.sm >= 3 else t.length  # mova, else a cmp per element
        else:
            n = t.size if isinstance(t, VectorType) else _register_rows(t)
        self.emit(n, 0, e.span)
        return _runtime(max(base.depth, index.depth), True)

    def e_unary(self, e: ir.Unary) -> _Val:
        v = self.expr(e.operand)
        if v.const:
            return CONST
        if e.op in ("-", "+"):
            return _runtime(v.depth, False)  # a source modifier (v is not a constant)
        self.emit(_register_rows(e.type), 0, e.span)
        return _runtime(v.depth, True)

    def e_binary(self, e: ir.Binary) -> _Val:
        op = e.op
        if op == "+" or op == "-":  # (a product's class tested here: most operands are leaves)
            if type(e.left) is ir.Binary and _is_float_mul(e.left):
                return self._mad(e, e.left, e.right)
            if type(e.right) is ir.Binary and _is_float_mul(e.right):
                return self._mad(e, e.right, e.left)
        # (a literal operand answered here, without the call to `expr`: most operands are leaves)
        left = CONST if type(e.left) is ir.Const else self.expr(e.left)
        right = CONST if type(e.right) is ir.Const else self.expr(e.right)
        if left.const and right.const:
            return CONST
        rows = _register_rows(e.type)
        # (a literal is a constant: `v.const and` spares the test of the other operands)
        if op == "+":
            if self.is_zero(e.left, left):
                return right
            if self.is_zero(e.right, right):
                return left
        if op == "*" and ((left.const and is_literal_zero(e.left)) or (right.const and is_literal_zero(e.right))):
            return CONST
        if left.const:
            self.literal(e.left)
        if right.const:
            self.literal(e.right)
        if op in ("+", "-", "*", "&&", "||"):
            n = rows
        elif op == "/":
            n = rows if right.const else _source_components(e.right) + (0 if is_literal_one(e.left) else rows)
            if _is_integer(e.type):
                n += 3 * rows  # truncation toward zero
        elif op == "%":
            n = (5 * rows) if right.const else _source_components(e.right) + 5 * rows
        elif op in _COMPARE:
            n = rows * (1 if is_literal_zero(e.left) or is_literal_zero(e.right) else 2)  # add, cmp
        elif op in _EQUALITY:
            n = rows * (2 if self.sm >= 3 else 3)  # add, abs, cmp
        else:
            n = 4 * rows  # integer bit operations emulated in float
        self.emit(n, 0, e.span)
        return _runtime(max(left.depth, right.depth), True)

    def _mad(self, e: ir.Binary, mul: ir.Binary, other: ir.Expr) -> _Val:
        # (a literal operand answered here, without the call to `expr`: most operands are leaves)
        a = CONST if type(mul.left) is ir.Const else self.expr(mul.left)
        b = CONST if type(mul.right) is ir.Const else self.expr(mul.right)
        c = CONST if type(other) is ir.Const else self.expr(other)
        if (a.const and is_literal_zero(mul.left)) or (b.const and is_literal_zero(mul.right)):
            return c  # x * 0 + c folds to c (a literal is a constant: `.const` spares the test)
        product_const = a.const and b.const
        if product_const:
            if c.const:
                return CONST
            self.literal(mul)  # folded: one `def` (c is computed)
        else:
            if a.const:
                self.literal(mul.left)
            if b.const:
                self.literal(mul.right)
            if c.const:
                self.literal(other)
        self.emit(_register_rows(e.type), 0, e.span)  # one mad (or add/mul when the product folds)
        return _runtime(max(a.depth, b.depth, c.depth), True)

    def e_select(self, e: ir.Select) -> _Val:
        cond, compare, _ = self.condition(e.condition, e.span)
        t, f = self.expr(e.if_true), self.expr(e.if_false)
        if cond.const and t.const and f.const:
            return CONST
        for x, v in ((e.if_true, t), (e.if_false, f)):
            if v.const:
                self.literal(x)
        per = 2 if compare in _EQUALITY else 1
        self.emit(per * _register_rows(e.type), 0, e.span)
        return _runtime(max(cond.depth, t.depth, f.depth), True)

    def e_convert(self, e: ir.Convert) -> _Val:
        v = self.expr(e.operand)
        if v.const or e.mode is not ir.ConvertMode.KIND:
            return v
        src, dst = _kind(e.operand.type), _kind(e.type)
        rows = _register_rows(e.type)
        if src is not None and dst is not None and src.is_float and dst.is_integer:
            self.emit(3 * rows, 0, e.span)  # frc, add, cmp: truncation toward zero
            return _runtime(v.depth, True)
        if dst is ScalarKind.BOOL and src is not ScalarKind.BOOL:
            self.emit(rows, 0, e.span)  # cmp against zero
            return _runtime(v.depth, True)
        return v

    def e_construct(self, e: ir.Construct) -> _Val:
        vals = [self.expr(a) for a in e.args]
        if all(v.const for v in vals):
            return CONST
        depth = max(v.depth for v in vals)
        if len(vals) == 1:
            return vals[0]
        if isinstance(e.type, ScalarType | VectorType | MatrixType):
            consts = [a for a, v in zip(e.args, vals, strict=True) if v.const]
            for a in consts:
                self.literal(a)
            # Computed parts are written in place; the result is built in the register of one of
            # the other sources, and each further source (and the literals, together) is a mov.
            sources = {_root(a) or id(a) for a, v in zip(e.args, vals, strict=True) if not v.const and not v.fresh}
            movs = max(len(sources) - 1, 0) + (1 if consts else 0)
            self.emit(movs, 0, e.span)
        return _runtime(depth, True)

    def e_call(self, e: ir.Call) -> _Val:
        fn = e.function
        vals: list[_Val | None] = []
        for arg, p in zip(e.args, fn.params, strict=False):
            vals.append(None if p.direction is ir.Direction.OUT else self.expr(arg))
        depth = max((v.depth for v in vals if v is not None), default=0)
        if fn in self.calling or fn.body is None:
            return _runtime(depth, True)
        key = (fn, tuple(None if v is None else (v.const, v.depth) for v in vals))
        done = self.memo.get(key)
        if done is None:
            done = self.memo[key] = self._inline(fn, vals)
        tally, result, outs = done
        self.tally.merge(tally)
        for arg, p, out in zip(e.args, fn.params, outs, strict=False):
            if p.direction is not ir.Direction.IN:
                self.write(_root(arg), out, isinstance(arg, ir.VarRef), arg.span)
        return result

    def _inline(self, fn: ir.Function, vals: list[_Val | None]) -> tuple[_Tally, _Val, list[_Val]]:
        outer_tally = self.tally
        self.tally = _Tally()
        self.keys.clear()
        for p, v in zip(fn.params, vals, strict=False):
            self.versions[p] = self.versions.get(p, 0) + 1
            self.make_const(p, v is not None and v.const)
            self.set_depth(p, v.depth if v is not None else 0)
        frame = _Frame(False)
        self.frames.append(frame)
        self.calling.add(fn)
        try:
            assert fn.body is not None
            self.stmt(fn.body)
        finally:
            self.frames.pop()
            self.calling.discard(fn)
            tally, self.tally = self.tally, outer_tally
        outs = [_Val(p in self.const_vars, self.depth.get(p, 0), True) for p in fn.params]
        slots = tally.arith + tally.tex
        self.fn_slots[fn.name] = max(self.fn_slots.get(fn.name, 0), slots)
        return tally, frame.result or CONST, outs

    def e_assign(self, e: ir.Assign) -> _Val:
        v = self.expr(e.value)
        target = e.target
        while isinstance(target, _SELECTIONS):
            if isinstance(target, ir.Index) and not self.expr(target.index).const:
                t = target.base.type
                self.emit(t.length if isinstance(t, ArrayType) else _components(t), 0, e.span)
            target = target.base
        var = target.var if type(target) is ir.VarRef else None
        whole = type(e.target) is ir.VarRef
        # (a literal is a constant, and a raw input a variable or a part of one: the cheap tests first)
        self.write(var, v, whole, e.span, v.const and is_literal_zero(e.value))
        if var is not None and whole and type(e.value) in _RAW_SHAPES and self._is_raw(e.value):
            self.raw_vars.add(var)
        return v

    def e_sequence(self, e: ir.Sequence) -> _Val:
        v = CONST
        for x in e.exprs:
            v = self.expr(x)
        return v

    def e_intrinsic(self, e: ir.IntrinsicCall) -> _Val:
        name = e.name
        if name.startswith("tex"):
            return self._texture(e)
        vals: list[_Val] = []
        for i, a in enumerate(e.args):
            vals.append(CONST if i in e.out_args else self.expr(a))
        ins = [v for i, v in enumerate(vals) if i not in e.out_args]
        depth = max((v.depth for v in ins), default=0)
        if name == "clip":
            self.emit(0, 1, e.span)  # texkill
            return _runtime(depth, False)
        if all(v.const for v in ins):
            for i in e.out_args:
                self.write(_root(e.args[i]), CONST, isinstance(e.args[i], ir.VarRef))
            return CONST
        for i, (a, v) in enumerate(zip(e.args, vals, strict=True)):
            if v.const and i not in e.out_args:
                self.literal(a)
        n = self._intrinsic_slots(e, vals)
        self.emit(n, 0, e.span)
        result = _runtime(depth, n > 0 or (name == "saturate" and vals[0].fresh))
        for i in e.out_args:
            self.write(_root(e.args[i]), _runtime(result.depth, True), isinstance(e.args[i], ir.VarRef))
        return result

    def _intrinsic_slots(self, e: ir.IntrinsicCall, vals: list[_Val]) -> int:
        name = e.name
        t0 = e.args[0].type if e.args else e.type
        rows = _register_rows(t0)
        n = _row_components(t0)
        if name == "mul":
            return _mul_slots(e.args[0].type, e.args[1].type)
        if name in VECTOR_INTRINSICS:
            return vector_slots(name, _components(t0))
        if name == "determinant":
            return determinant_slots(rows)
        if name == "saturate" or (name == "clamp" and is_literal_zero(e.args[1]) and is_literal_one(e.args[2])):
            return 0 if vals[0].fresh else rows  # _sat on the instruction that made it, else mov_sat
        if name == "pow":
            exponent = fold(e.args[1]) if vals[1].const else None
            k = float(exponent[0]) if exponent and len(set(exponent)) == 1 else None
            return pow_slots(k, n) * rows
        if name == "smoothstep" and vals[0].const and vals[1].const:
            return 4 * rows  # mad_sat with the folded edges, then t * t * (3 - 2t)
        if name == "fmod" and vals[1].const:
            return 5 * rows
        if name == "step" and (is_literal_zero(e.args[0]) or is_literal_zero(e.args[1])):
            return rows  # a single cmp
        return intrinsic_slots(name, n, self.sm) * rows

    def _texture(self, e: ir.IntrinsicCall) -> _Val:
        sampler = _root(e.args[0]) if e.args else None
        if sampler is not None and sampler.kind is ir.VarKind.UNIFORM:
            self.uniforms.add(sampler)
        vals = [self.expr(a) for a in e.args[1:]]
        # D3D's orders: a read at an interpolated coordinate (t#) is level 1; at a computed one
        # (an r#) "first-order dependent", level 2; one whose coordinate depends on a level-n
        # read (n >= 2) is level n + 1. ps_2_0 allows third order: level 4.
        if len(e.args) == 2 and self._is_raw(e.args[1]):
            depth = 1
        else:
            depth = max(max((v.depth for v in vals), default=0), 1) + 1
        self.max_depth = max(self.max_depth, depth)
        arith = 0
        if len(e.args) > 1 and self._coordinate_mov(e.args[1], vals[0]):
            arith += 1
        for a, v in zip(e.args[1:], vals, strict=True):
            if v.const:
                self.literal(a)
        if e.name.endswith("lod"):
            arith += 1  # texldl takes 2 slots
        elif e.name.endswith("grad"):
            arith += 2  # texldd takes 3 slots
        self.emit(arith, 1, e.span)
        return _runtime(depth, False)

    def _is_raw(self, e: ir.Expr) -> bool:
        """Whether `e` is an interpolated input as it comes (a t# register, at most truncated)."""
        while isinstance(e, ir.Convert) and e.mode is ir.ConvertMode.TRUNCATE:
            e = e.operand
        if isinstance(e, ir.Swizzle):
            if e.components != tuple(range(len(e.components))):
                return False
            e = e.base
        while isinstance(e, ir.Member):
            e = e.base
        return isinstance(e, ir.VarRef) and e.var in self.raw_vars

    def _coordinate_mov(self, coord: ir.Expr, v: _Val) -> bool:
        """texld reads its coordinate from a t# or r# register, unswizzled in ps_2_0."""
        if v.const:
            return True
        while isinstance(coord, ir.Convert) and coord.mode is ir.ConvertMode.TRUNCATE:
            coord = coord.operand
        root = _root(coord)
        if root is not None and root.kind is ir.VarKind.UNIFORM:
            return True
        if self.sm < 3 and isinstance(coord, ir.Swizzle):
            return coord.components != tuple(range(len(coord.components)))
        return False

    # ------------------------------------------------------------------ temporaries
    def _temporaries(self) -> int:
        """Most registers held by live local variables at once (scalars and pairs pack four to one)."""
        events: list[tuple[int, int, int]] = []
        for var, (start, end) in self.intervals.items():
            full, comps = _register_shape(var.type)
            events.append((start, full, comps))
            events.append((end + 1, -full, -comps))
        events.sort()
        peak = full = comps = 0
        i = 0
        while i < len(events):
            t = events[i][0]
            while i < len(events) and events[i][0] == t:
                full += events[i][1]
                comps += events[i][2]
                i += 1
            peak = max(peak, full + math.ceil(comps / 4))
        busy = self.tally.arith + self.tally.tex > 0
        return max(peak, 1 if busy else 0)


# node type -> a function giving ([tag, the attributes that distinguish the node], its operands)
# for CSE keys (one call per node: a key is made for every node the walk meets); the operands'
# keys carry their types, so only conversions and constructors name theirs.
_KEY_PARTS: dict[type, Callable[[object], tuple[list[object], Iterable[ir.Expr]]]] = {
    ir.Swizzle: lambda e: (["s", e.components], (e.base,)),
    ir.MatrixElements: lambda e: (["m", e.elements], (e.base,)),
    ir.Member: lambda e: (["f", e.field], (e.base,)),
    ir.Index: lambda e: (["i"], (e.base, e.index)),
    ir.Unary: lambda e: (["u", e.op], (e.operand,)),
    ir.Select: lambda e: (["?"], (e.condition, e.if_true, e.if_false)),
    ir.Convert: lambda e: (["x", e.mode, e.type], (e.operand,)),
    ir.Construct: lambda e: (["n", e.type], e.args),
    ir.IntrinsicCall: lambda e: (["t", e.name], e.args),
    ir.Call: lambda e: (["call", e.function], e.args),
}

_CSE_NODES = frozenset((ir.Binary, ir.Unary, ir.IntrinsicCall, ir.Select, ir.Convert, ir.Construct, ir.Index,
                        ir.Call))

_STMTS = {
    ir.Block: _Estimator.s_block,
    ir.Declare: _Estimator.s_declare,
    ir.ExprStmt: _Estimator.s_expr,
    ir.Return: _Estimator.s_return,
    ir.Discard: _Estimator.s_discard,
    ir.Break: _Estimator.s_break,
    ir.Continue: _Estimator.s_break,
    ir.If: _Estimator.s_if,
    ir.Switch: _Estimator.s_switch,
    ir.For: _Estimator.s_loop,
    ir.While: _Estimator.s_loop,
    ir.DoWhile: _Estimator.s_loop,
}

_EXPRS = {  # constants and variable reads are answered by `expr` itself
    ir.Swizzle: _Estimator.e_select_part,
    ir.MatrixElements: _Estimator.e_select_part,
    ir.Member: _Estimator.e_select_part,
    ir.Index: _Estimator.e_index,
    ir.Unary: _Estimator.e_unary,
    ir.Binary: _Estimator.e_binary,
    ir.Select: _Estimator.e_select,
    ir.Convert: _Estimator.e_convert,
    ir.Construct: _Estimator.e_construct,
    ir.Call: _Estimator.e_call,
    ir.IntrinsicCall: _Estimator.e_intrinsic,
    ir.Assign: _Estimator.e_assign,
    ir.Sequence: _Estimator.e_sequence,
}


def _rough(module: ir.Module) -> SlotEstimate:
    """A flat count without recursion (one slot per operation, loops once): for pathological nesting.
    A called function's body is counted once, where it is first called. (One `nodes` walk per
    function body and a test of each node's class by identity: this runs on megabyte expressions.)"""
    arith = tex = 0
    seen: set[int] = set()
    pending = [module.entry.body] if module.entry is not None and module.entry.body else []
    counted = _ROUGH_ARITH
    while pending:
        for node in node_list(pending.pop()):
            t = type(node)
            if t is ir.Call:
                fn = node.function
                if id(fn) not in seen and fn.body is not None:
                    seen.add(id(fn))
                    pending.append(fn.body)
            elif t is ir.IntrinsicCall:
                if node.name.startswith("tex"):
                    tex += 1
                else:
                    arith += 1
            elif t in counted:
                arith += 1
    return SlotEstimate(module.profile, arith, tex, 1 if tex else 0, 1, 0, arith + tex, True, (), ())


_ROUGH_ARITH = frozenset((ir.Binary, ir.Unary, ir.Select))


# --------------------------------------------------------------------------- certain liveness
def _certainly_live(body: ir.Stmt) -> set[int]:
    """ids of the entry point's top-level assignments that certainly feed its final `return`: a
    backward liveness pass over the straight-line statements before it (plain blocks opened),
    which stops at the first it cannot follow (a branch, a loop, an indexed write, ...). Only
    reads the estimate's dead-code elimination follows too: an operand multiplied by a literal
    zero folds away, and a call's arguments are not followed (its result may be a constant)."""
    stmts = _straight_line(body)
    if not stmts or type(stmts[-1]) is not ir.Return or stmts[-1].value is None:
        return set()
    read = _reads(stmts[-1].value)
    live = set(read) if read is not None else None
    claimed: set[int] = set()
    for s in reversed(stmts[:-1]):
        if live is None:
            break
        t = type(s)
        whole = True
        if t is ir.Declare:
            var, value = s.var, s.init
        elif t is ir.ExprStmt and type(s.expr) is ir.Assign and not s.expr.yields_old:
            target, value = s.expr.target, s.expr.value
            whole = type(target) is ir.VarRef
            while type(target) is ir.Swizzle or type(target) is ir.Member:
                target = target.base
            if type(target) is not ir.VarRef:
                break
            var = target.var
        else:
            break
        if value is None:  # zero: a constant, which no read depends on
            live.discard(var)
            continue
        reads = _reads(value)
        if reads is None:
            break
        if var in live:
            claimed.add(id(s))
            if whole:
                live.discard(var)
            live.update(reads)
    return claimed


def _straight_line(body: ir.Stmt) -> list[ir.Stmt]:
    """The statements of `body`, plain blocks opened (their variables are objects of their own)."""
    out: list[ir.Stmt] = []
    stack = [body]
    while stack:
        s = stack.pop()
        if type(s) is ir.Block:
            stack.extend(reversed(s.body))
        else:
            out.append(s)
    return out


def _reads(e: ir.Expr) -> list[ir.Variable] | None:
    """The variables `e` reads, or None where it is more than arithmetic and calls on variables.
    (One stack and no call per node: this runs on every statement of a megabyte chain.)"""
    out: list[ir.Variable] = []
    stack = [e]
    pop, push = stack.pop, stack.append
    while stack:
        x = pop()
        t = type(x)
        if t is ir.VarRef:
            out.append(x.var)
        elif t is ir.Binary:
            left, right = x.left, x.right
            if x.op != "*" or not (_zero(left) or _zero(right)):
                push(left)
                push(right)
        elif t is ir.Unary or t is ir.Convert:
            push(x.operand)
        elif t is ir.Swizzle or t is ir.Member:
            push(x.base)
        elif t is ir.Construct:
            stack.extend(x.args)
        elif t is ir.Call or t is ir.IntrinsicCall:
            # no read followed; only the arguments' own writes would matter (none may hide there)
            if (x.out_args if t is ir.IntrinsicCall else any(p.direction is not ir.Direction.IN
                                                             for p in x.function.params)):
                return None
            if any(_reads(a) is None for a in x.args):
                return None
        elif t is not ir.Const:
            return None
    return out


def _zero(e: ir.Expr) -> bool:
    """`is_literal_zero`, a literal answered without its call."""
    t = type(e)
    if t is ir.Const:
        return not any(e.value)
    return t is not ir.VarRef and t is not ir.Binary and is_literal_zero(e)


# --------------------------------------------------------------------------- helpers
def _root(e: ir.Expr) -> ir.Variable | None:
    while isinstance(e, ir.Swizzle | ir.Index | ir.Member | ir.MatrixElements | ir.Convert):
        e = e.operand if isinstance(e, ir.Convert) else e.base
    return e.var if isinstance(e, ir.VarRef) else None


def _pure(fn: ir.Function) -> bool:
    """A function whose result is all it does: only `in` parameters, no static or global writes."""
    if any(p.direction is not ir.Direction.IN for p in fn.params) or fn.body is None:
        return False
    for node in nodes(fn.body):
        if isinstance(node, ir.Assign):
            root = _root(node.target)
            if root is None or root.kind not in (ir.VarKind.LOCAL, ir.VarKind.PARAM):
                return False
        if isinstance(node, ir.Call | ir.Discard) or (isinstance(node, ir.IntrinsicCall) and node.name == "clip"):
            return False  # nested calls may write; discard and clip are effects
    return True


def _kind(t: Type) -> ScalarKind | None:
    return t.kind if isinstance(t, ScalarType | VectorType | MatrixType) else None


def _is_integer(t: Type) -> bool:
    k = _kind(t)
    return k is not None and k.is_integer


def _is_float_mul(e: ir.Expr) -> bool:
    if type(e) is not ir.Binary or e.op != "*":
        return False
    k = _kind(e.type)
    return k is not None and k.is_float


def _components(t: Type) -> int:
    try:
        return component_count(t)
    except TypeError:
        return 1


def _source_components(e: ir.Expr) -> int:
    """Components an rcp must work on: a splatted scalar is one."""
    if isinstance(e, ir.Convert) and e.mode is ir.ConvertMode.SPLAT:
        return _components(e.operand.type)
    return _components(e.type)


def _register_rows(t: Type) -> int:
    """Registers (instructions) one vector operation on a value of type `t` needs."""
    if type(t) is ScalarType or type(t) is VectorType:  # the commonest, answered first
        return 1
    if isinstance(t, MatrixType):
        return t.rows
    if isinstance(t, ArrayType):
        return t.length * _register_rows(t.element)
    if isinstance(t, StructType):
        return sum(_register_rows(f.type) for f in t.fields)
    return 1


def _row_components(t: Type) -> int:
    if isinstance(t, MatrixType):
        return t.cols
    if isinstance(t, VectorType):
        return t.size
    return 1


def _register_shape(t: Type) -> tuple[int, int]:
    """(whole registers, loose components) a variable needs: float3/float4 take a register, smaller pack."""
    if isinstance(t, ArrayType):
        full, comps = _register_shape(t.element)
        return t.length * (full + (1 if comps else 0)), 0
    if isinstance(t, StructType):
        full = comps = 0
        for f in t.fields:
            a, b = _register_shape(f.type)
            full, comps = full + a, comps + b
        return full, comps
    if isinstance(t, MatrixType):
        return t.rows, 0
    n = _row_components(t)
    return (1, 0) if n >= 3 else (0, n)


def _output_registers(t: Type) -> int:
    if isinstance(t, StructType):
        return max(1, sum(1 for f in t.fields if f.semantic))
    return 1


def _mul_slots(a: Type, b: Type) -> int:
    """mul(a, b): a dp per result component, or a mad per inner component, whichever is fewer."""
    if _is_scalar_like(a) or _is_scalar_like(b):
        return _register_rows(b if _is_scalar_like(a) else a)
    if isinstance(a, VectorType) and isinstance(b, VectorType):
        return dot_slots(min(a.size, b.size))
    if isinstance(a, VectorType) and isinstance(b, MatrixType):
        n = min(a.size, b.rows)
        return min(b.cols * dot_slots(n), n)
    if isinstance(a, MatrixType) and isinstance(b, VectorType):
        n = min(a.cols, b.size)
        return min(a.rows * dot_slots(n), n)
    if isinstance(a, MatrixType) and isinstance(b, MatrixType):
        n = min(a.cols, b.rows)
        return a.rows * min(b.cols * dot_slots(n), n)
    return 1


def _is_scalar_like(t: Type) -> bool:
    return isinstance(t, ScalarType) or (isinstance(t, VectorType) and t.size == 1)


def _heaviest(spans: dict[int, int], span_of: dict[int, Span]) -> tuple[tuple[Span, int], ...]:
    """Slots per source line (macro uses stand for their expansions), costliest first.
    `spans`: id of a span -> slots; `span_of`: id -> the span."""
    lines: dict[tuple[int, int], list] = {}  # (id of the file, the line's start) -> [slots, first span on it]
    for key, n in spans.items():
        if n <= 0:
            continue  # dead code given back
        span = span_of[key]
        while span.expanded_from is not None:
            span = span.expanded_from
        # the line's start from the file's table of line starts (its column says how far back):
        # a search back for the newline went through the whole line for every span on it (n**2
        # on a one-line megabyte)
        line = (id(span.file), span.start - span.file.line_col(span.start)[1] + 1)
        entry = lines.get(line)
        if entry is None:
            lines[line] = [n, span]
        else:
            entry[0] += n
    # costliest first, then by position, then as met; the whole-line spans are made for those
    # kept only (a Span and a search for the line's end per line was a tenth of the estimate of
    # a megabyte of statements)
    ranked = heapq.nsmallest(HEAVIEST_LINES, ((-n, line[1], i, span)
                                              for i, (line, (n, span)) in enumerate(lines.items())))
    out = []
    for slots, start, _, span in ranked:
        text = span.file.text
        end = text.find("\n", span.start)
        out.append((Span(span.file, start, len(text) if end < 0 else end), -slots))
    return tuple(out)
