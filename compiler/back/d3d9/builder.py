"""Writing D3D9 instructions over component values: folding, lane sharing, gathering, CSE.

`Builder` is the only place lowering emits instructions through. For every operation it
- folds lanes whose operands are all literals (float32 arithmetic, D3D9's rules: rcp(0) = inf,
  rsq and log take |x|) and drops lanes that simplify to an operand (x + 0, x * 1, x * 0);
- computes each distinct lane once: `float3(g, g, g) * 2` is one `mul` of one component;
- gathers a source whose components live in several registers (or mix literals and registers)
  into one temporary with `mov`s, and does the same in ps_2_0 for a swizzle the profile cannot
  express (ps_2_0 swizzles: identity, the four replicates, .yzxw, .zxyw, .wzyx);
- reuses an earlier identical instruction (common subexpressions: `sin(a)` and `cos(a)` share a
  `sincos`, a texture read twice is one `texld`), within the current flow-control scope.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence

from .asm import IDENTITY, SATURABLE_OPS, Dst, Inst, Lit, Op, Src, VReg
from .values import Comp, Num, RegComp, f32, is_literal

PS2_SWIZZLES = ((0, 1, 2, 3), (0, 0, 0, 0), (1, 1, 1, 1), (2, 2, 2, 2), (3, 3, 3, 3),
                (1, 2, 0, 3), (2, 0, 1, 3), (3, 2, 1, 0))


def legal_swizzle(swz: Sequence[int], lanes: Sequence[int], sm3: bool) -> bool:
    """Whether the lanes can read these components in one source (ps_2_0's short list of swizzles)."""
    if sm3:
        return True
    return _ps2_legal(tuple(map(swz.__getitem__, lanes)), tuple(lanes))  # (map: a third faster than a generator)


_LANES = ((), (0,), (0, 1), (0, 1, 2), (0, 1, 2, 3))  # the lanes of an operand read in full, by its length
REPLICATE = ((0, 0, 0, 0), (1, 1, 1, 1), (2, 2, 2, 2), (3, 3, 3, 3))  # the swizzle reading component k in every lane


@functools.cache  # a few hundred distinct questions over the library, asked for every operand
def _ps2_legal(components: tuple[int, ...], lanes: tuple[int, ...]) -> bool:
    if len(set(components)) <= 1:
        return True
    return any(all(p[lane] == c for lane, c in zip(lanes, components, strict=True)) for p in PS2_SWIZZLES)


def _nan_min(a: float, b: float) -> float:
    if math.isnan(a):
        return b
    if math.isnan(b):
        return a
    return min(a, b)


def _nan_max(a: float, b: float) -> float:
    if math.isnan(a):
        return b
    if math.isnan(b):
        return a
    return max(a, b)


def _mul(a: float, b: float) -> float:
    try:
        return a * b
    except OverflowError:  # pragma: no cover - floats do not raise on overflow
        return math.inf


def _frc(x: float) -> float:
    return x - math.floor(x) if math.isfinite(x) else math.nan


def _rcp(x: float) -> float:
    if x == 0:
        return math.copysign(math.inf, x)
    return 1.0 / x


def _rsq(x: float) -> float:
    x = abs(x)
    return math.inf if x == 0 else (0.0 if math.isinf(x) else 1.0 / math.sqrt(x))


def _exp(x: float) -> float:
    try:
        return 2.0**x
    except OverflowError:
        return math.inf


def _log(x: float) -> float:
    x = abs(x)
    if x == 0:
        return -math.inf
    return math.log2(x) if math.isfinite(x) else (x if not math.isnan(x) else x)


FOLD: dict[Op, Callable[..., float]] = {
    Op.MOV: lambda a: a,
    Op.ADD: lambda a, b: a + b,
    Op.MUL: _mul,
    Op.MAD: lambda a, b, c: f32(_mul(a, b)) + c,
    Op.MIN: _nan_min,
    Op.MAX: _nan_max,
    Op.FRC: _frc,
    Op.ABS: abs,
    Op.CMP: lambda a, b, c: b if a >= 0 else c,
    Op.RCP: _rcp,
    Op.RSQ: _rsq,
    Op.EXP: _exp,
    Op.LOG: _log,
}


_MAD = Op.MAD  # (read at every component-wise call: a module global costs less than an enum member)

# Far past what either profile runs (ps_3_0: 512 slots): a lowering that gets here is unrolling
# a loop the profile cannot hold, so it stops before the flattening grows without bound.
MAX_CODE = 8192


class CodeTooLong(Exception):
    """The lowering emitted more than its builder's max_code instructions."""


class Builder:
    """Instructions in program order, over virtual registers (see the module docstring).

    The instructions it makes most often are built with positional arguments, in the order of
    Inst's fields (op, dst, srcs, sat, pp, controls, span, read): keywords cost Inst's generated
    __init__ half as much again, once per instruction."""

    def __init__(self, sm3: bool, max_code: int = MAX_CODE) -> None:
        self.sm3 = sm3
        self.max_code = max_code
        self.code: list[Inst] = []
        self.span = None  # the source span instructions are attributed to
        self._next_id = 0
        self._cse: dict = {}
        self._scopes: list[dict] = []
        self._generation: dict[int, int] = {}  # home VReg id -> writes so far
        self._homes = False  # whether any home VReg exists (until one does, a key is its components)
        # Arithmetic on `half` values gets fxc's partial-precision modifier (_pp): the lowering sets
        # this while it lowers a half-typed expression. It is part of every instruction's CSE key
        # (the same operation at full precision is another value).
        self.partial = False

    # ------------------------------------------------------------------ registers and scopes
    def vreg(self, size: int, aligned: bool = False, home: bool = False) -> VReg:
        v = VReg(self._next_id, size, aligned or (not self.sm3 and size >= 2), home)
        self._next_id += 1
        self._homes = self._homes or home
        return v

    def emit(self, inst: Inst) -> Inst:
        if inst.span is None:
            inst.span = self.span
        self.code.append(inst)
        if len(self.code) > self.max_code:
            raise CodeTooLong
        if inst.dst is not None and isinstance(inst.dst.reg, VReg) and inst.dst.reg.home:
            self.touch(inst.dst.reg)
        return inst

    def _computed(self, inst: Inst) -> None:
        """`emit` of an instruction made here, its span given, writing a new temporary (no home to
        touch): what emit does to it, without the tests (this runs once per instruction computed)."""
        code = self.code
        code.append(inst)
        if len(code) > self.max_code:
            raise CodeTooLong

    def touch(self, home: VReg) -> None:
        """A home register changes (written, or about to change in a loop): forget what read it."""
        self._generation[home.id] = self._generation.get(home.id, 0) + 1

    def push_scope(self) -> None:
        """Entering a branch or loop body: what is computed inside is not available after it."""
        self._scopes.append(dict(self._cse))

    def pop_scope(self) -> None:
        self._cse = self._scopes.pop()

    def _key(self, c: Comp) -> object:
        if isinstance(c, RegComp) and isinstance(c.reg, VReg) and c.reg.home:
            return (c, self._generation.get(c.reg.id, 0))
        return c

    def _keys(self, comps: Sequence[Comp]) -> tuple:
        if not self._homes:  # no component can read a home register: each is its own key
            return tuple(comps)
        return tuple(self._key(c) for c in comps)

    # ------------------------------------------------------------------ operands
    def source(self, comps: Sequence[Comp], lanes: Sequence[int] | None = None,
               identity: bool = False) -> Src:
        """One operand whose lane k reads comps[k] (k in `lanes`, default all): a literal vector, a
        swizzled register, or (when the components live apart) a gathered temporary.
        `identity`: the operand must read its register unswizzled (ps_2_0 texld coordinates)."""
        if lanes is None and len(comps) == 1:
            # most operands (three in five over the library): one component, read as a replicate,
            # which every profile allows; what the general case below gives, without its loops
            c = comps[0]
            if isinstance(c, float):
                return Src(Lit((c, 0.0, 0.0, 0.0)))
            if not identity:
                return Src(c.reg, REPLICATE[c.comp], c.neg, c.abs)
        elif lanes is None:
            first = comps[0]
            if isinstance(first, float):
                # a vector of literals (the lanes past it read 0)
                for c in comps:
                    if not isinstance(c, float):
                        break
                else:
                    return Src(Lit(tuple(comps) + (0.0,) * (4 - len(comps))))  # type: ignore[arg-type]
            elif not identity:
                # most other operands: every lane of one register, with the same modifiers
                swz = self._one_register_swizzle(comps)
                if swz is not None:
                    return Src(first.reg, swz, first.neg, first.abs)
        lanes = range(len(comps)) if lanes is None else lanes
        # one pass over the lanes: all literals, or all of one register with the same modifiers?
        literals = False
        one: RegComp | None = None  # the first register component; `mixed` once another differs
        mixed = False
        for k in lanes:
            c = comps[k]
            if isinstance(c, float):
                literals = True
            elif one is None:
                one = c
            elif not mixed and (c.neg != one.neg or c.abs != one.abs or (c.reg is not one.reg and c.reg != one.reg)):
                mixed = True
        if one is None:
            values = [0.0, 0.0, 0.0, 0.0]
            for k in lanes:
                values[k] = comps[k]  # type: ignore[assignment]
            return Src(Lit(tuple(values)))  # type: ignore[arg-type]
        first = comps[lanes[0]]
        if not mixed and not literals:
            swz = list(IDENTITY) if identity else [first.comp] * 4  # type: ignore[union-attr]
            for k in lanes:
                swz[k] = comps[k].comp  # type: ignore[union-attr]
            if identity:
                ok = all(swz[k] == k for k in lanes) and not first.neg and not first.abs  # type: ignore[union-attr]
            else:
                ok = legal_swizzle(swz, lanes, self.sm3)
            if ok:
                return Src(first.reg, tuple(swz), first.neg, first.abs)  # type: ignore[union-attr, arg-type]
        full = [comps[k] if k in lanes else comps[lanes[0]] for k in range(max(lanes) + 1)]
        reg = self.gather(full, aligned=True)
        return Src(reg)

    def _one_register_swizzle(self, comps: Sequence[Comp]) -> tuple[int, int, int, int] | None:
        """The swizzle reading comps[k] into lane k (every lane), the lanes past them replicating
        comps[0], where all are components of one register with the same modifiers and the profile
        has that swizzle; else None (the general path of `source` decides)."""
        first = comps[0]
        reg, neg, ab = first.reg, first.neg, first.abs  # type: ignore[union-attr]
        swz = []
        for c in comps:
            if isinstance(c, float) or c.neg != neg or c.abs != ab or (c.reg is not reg and c.reg != reg):
                return None
            swz.append(c.comp)
        n = len(swz)
        swz += [first.comp] * (4 - n)  # type: ignore[union-attr]
        if self.sm3 or _ps2_legal(tuple(swz[:n]), _LANES[n]):
            return tuple(swz)  # type: ignore[return-value]
        return None

    def gather(self, comps: Sequence[Comp], aligned: bool = False) -> VReg:
        """A temporary holding `comps` at its components 0, 1, ... (movs, one per source register)."""
        key = ("gather", self._keys(comps), aligned)
        found = self._cse.get(key)
        if found is not None:
            return found
        reg = self.vreg(len(comps), aligned=aligned)
        groups: dict[object, list[int]] = {}
        for k, c in enumerate(comps):
            g = "lit" if is_literal(c) else (c.reg, c.neg, c.abs)  # type: ignore[union-attr]
            groups.setdefault(g, []).append(k)
        for g, lanes in groups.items():
            if g == "lit":
                values = [0.0] * 4
                for k in lanes:
                    values[k] = comps[k]  # type: ignore[assignment]
                self._mov_lanes(reg, lanes, Src(Lit(tuple(values))))  # type: ignore[arg-type]
                continue
            src_reg, neg, ab = g  # type: ignore[misc]
            swz = [comps[lanes[0]].comp] * 4  # type: ignore[union-attr]
            for k in lanes:
                swz[k] = comps[k].comp  # type: ignore[union-attr]
            if legal_swizzle(swz, lanes, self.sm3):
                self._mov_lanes(reg, lanes, Src(src_reg, tuple(swz), neg, ab))
            else:
                self._mov_by_ps2_swizzles(reg, lanes, [comps[k].comp for k in lanes], Src(src_reg, IDENTITY, neg, ab))  # type: ignore[union-attr]
        self._cse[key] = reg
        return reg

    def _mov_by_ps2_swizzles(self, reg: VReg, lanes: list[int], wanted: list[int], src: Src) -> None:
        """ps_2_0, where one swizzle cannot read these components into these lanes: the fewest movs
        of ps_2_0's swizzles, the one serving the most lanes first (`mov r0.xyw, t1` then
        `mov r0.z, t1.w`, as fxc writes it). A replicate serves any one lane, so each mov serves one."""
        want = dict(zip(lanes, wanted, strict=True))
        while want:
            best, served = max(((p, [k for k, c in want.items() if p[k] == c]) for p in PS2_SWIZZLES),
                               key=lambda ps: len(ps[1]))
            self._mov_lanes(reg, served, Src(src.reg, best, src.neg, src.abs))
            for k in served:
                del want[k]

    def _mov_lanes(self, reg: VReg, lanes: list[int], src: Src) -> None:
        mask = 0
        for k in lanes:
            mask |= 1 << k
        self.emit(Inst(Op.MOV, Dst(reg, mask), [src]))

    # ------------------------------------------------------------------ computing
    def componentwise(self, op: Op, args: Sequence[Num], sat: bool = False) -> Num:
        """A component-wise instruction (add, mul, mad, min, max, frc, abs, cmp, dsx, dsy, mov) on
        values of equal length; lanes that fold or simplify cost nothing, equal lanes are shared."""
        n = len(args[0])
        if op is _MAD and not sat and all(isinstance(a, float) and a == 0.0 for a in args[2]):
            return self.componentwise(Op.MUL, args[:2])
        # what _simplify needs of the opcode, looked up once for all lanes
        fold = FOLD.get(op)
        rule = None if sat else _RULES.get(op)
        if n == 1:  # most calls (two in three over the library): one lane, nothing to share
            lane = tuple([a[0] for a in args])
            r = _simplify(lane, fold, rule, sat)
            return (r if r is not None else self._lane(op, lane, sat),)
        lanes = list(zip(*args, strict=False))  # as args[i][k] for k < len(args[0])
        if (rule is None or op in _LITERAL_RULES) and not _has_literal(args):
            results: list = [None] * n  # a lane folds or simplifies only with a literal operand
        else:
            results = [_simplify(lane, fold, rule, sat) for lane in lanes]
        if results.count(None) == n:
            cols = [a if len(a) == n else a[:n] for a in args]
            for col in cols:
                if len(set(col)) == n:
                    # every lane computes, and differs from the others (this operand's components
                    # do): the instruction's sources are the operands as they are, its result the value
                    return tuple(self._instruction(op, cols, sat))
        pending: dict[tuple, tuple[tuple, list[int]]] = {}  # key of a distinct lane -> (lane, where)
        homes = self._homes
        for k, lane in enumerate(lanes):
            if results[k] is None:
                key = self._keys(lane) if homes else lane  # (what _keys gives without homes)
                found = pending.get(key)
                if found is None:
                    pending[key] = (lane, [k])
                else:
                    found[1].append(k)
        if not pending:
            return tuple(results)  # type: ignore[arg-type]
        if len(pending) == 1:  # every lane that computes computes the same: one replicated lane
            ((lane, ks),) = pending.values()
            comp = self._lane(op, lane, sat)
            for k in ks:
                results[k] = comp
            return tuple(results)  # type: ignore[arg-type]
        groups = list(pending.values())
        out = self._instruction(op, list(zip(*(lane for lane, _ in groups), strict=True)), sat)
        for comp, (_, ks) in zip(out, groups, strict=True):
            for k in ks:
                results[k] = comp
        return tuple(results)  # type: ignore[arg-type]

    def _lane(self, op: Op, lane: tuple, sat: bool) -> RegComp:
        """`_instruction` of one lane (source i reads lane[i]), the shape of most instructions: the
        same CSE key, with each operand a replicate or a literal made here (what `source` gives
        one component) instead of through the general paths."""
        homes = self._homes
        key = (op, tuple([(self._key(c),) if homes else (c,) for c in lane]), sat, 0, None, self.partial)
        out: list[RegComp] = []  # filed now, filled below: the key is hashed once (see _instruction)
        found = self._cse.setdefault(key, out)
        if found is not out:
            return found[0]
        dst = self.vreg(1)
        srcs = []  # (a loop: measured a fifth faster than the comprehension for one to three operands)
        for c in lane:
            srcs.append(Src(Lit((c, 0.0, 0.0, 0.0))) if isinstance(c, float) else Src(c.reg, REPLICATE[c.comp], c.neg, c.abs))
        self._computed(Inst(op, Dst(dst, 1), srcs, sat, self.partial and op in SATURABLE_OPS, 0, self.span))
        comp = RegComp(dst, 0)
        out.append(comp)
        return comp

    def _instruction(self, op: Op, cols: list[Sequence[Comp]], sat: bool = False, controls: int = 0,
                     size: int | None = None, aligned: bool = False) -> list[RegComp]:
        keys = tuple(map(self._keys if self._homes else tuple, cols))  # (tuple: what _keys gives without homes)
        key = (op, keys, sat, controls, size, self.partial)
        # The result's list is filed under the key at once and filled below, so that a new key (most
        # are) is hashed once, not for a lookup and again to store it. Nothing reads the key before
        # the list is filled (the sources' gathers file keys of another shape), and an exception on
        # the way (CodeTooLong) abandons the whole lowering.
        out: list[RegComp] = []
        found = self._cse.setdefault(key, out)
        if found is not out:
            return found
        m = size if size is not None else len(cols[0])
        dst = self.vreg(m, aligned=aligned)
        srcs = list(map(self.source, cols))
        self._computed(Inst(op, Dst(dst, (1 << m) - 1), srcs, sat, self._pp(op), controls, self.span))
        out += [RegComp(dst, k) for k in range(m)]
        return out

    def scalar(self, op: Op, args: Sequence[Comp]) -> Comp:
        """rcp, rsq, exp, log of one component (the instruction replicates its result)."""
        for a in args:
            if not isinstance(a, float):
                return self._lane(op, tuple(args), False)  # (what _instruction gives one lane)
        return f32(FOLD[op](*args))

    def scalars(self, op: Op, value: Num) -> Num:
        """A scalar instruction on each distinct component of a value, the results side by side in
        one temporary (as fxc writes `rcp r0.x; rcp r0.y`), so the vector reads as one operand."""
        if len(value) == 1:  # (most calls) nothing to put side by side
            return (self.scalar(op, value),)
        new: dict[object, tuple[int, Comp]] = {}
        for k, c in enumerate(value):
            key = self._scalar_key(op, c)
            if not is_literal(c) and key not in self._cse and key not in new:
                new[key] = (k, c)
        if len(new) >= 2:
            reg = self.vreg(len(value))
            for key, (k, c) in new.items():
                self.emit(Inst(op, Dst(reg, 1 << k), [self.source([c])], pp=self._pp(op)))
                self._cse[key] = [RegComp(reg, k)]
        return tuple([self.scalar(op, (c,)) for c in value])

    def _scalar_key(self, op: Op, c: Comp) -> tuple:
        """The key `_instruction` files a scalar instruction of `c` under."""
        return (op, ((self._key(c),),), False, 0, None, self.partial)

    def _pp(self, op: Op) -> bool:
        """Whether an instruction made now is partial precision (arithmetic only: fxc writes
        texture reads and copies of half values at full precision as often as not)."""
        return self.partial and op in SATURABLE_OPS

    def dot(self, a: Num, b: Num) -> Comp:
        """dot(a, b): mul for one component, dp2add for two, dp3, dp4; literal zero lanes dropped."""
        lanes = [k for k in range(len(a)) if not (_zero(a[k]) or _zero(b[k]))]
        if not lanes:
            return 0.0
        a2, b2 = [a[k] for k in lanes], [b[k] for k in lanes]
        if all(is_literal(c) for c in a2 + b2):
            return f32(math.fsum(f32(x * y) for x, y in zip(a2, b2, strict=True)))  # type: ignore[operator]
        if len(lanes) == 1:
            return self.componentwise(Op.MUL, [(a2[0],), (b2[0],)])[0]
        if len(lanes) == 2:
            return self.fixed(Op.DP2ADD, [a2, b2, [0.0]], 1)[0]
        return self.fixed(Op.DP3 if len(lanes) == 3 else Op.DP4, [a2, b2], 1)[0]

    def fixed(self, op: Op, cols: list[Sequence[Comp]], size: int, controls: int = 0,
              identity: tuple[int, ...] = (), aligned: bool = False, read: tuple[int, ...] = ()) -> list[RegComp]:
        """A fixed-lane instruction: source i reads cols[i][k] in lane k; the result has `size`
        components (a replicated scalar: 1). `identity` lists sources that must be unswizzled;
        `read` (texture reads) the lanes of the coordinates (and gradients) that matter."""
        key = (op, tuple(map(self._keys, cols)), controls, size, identity, read, self.partial)
        out: list[RegComp] = []  # filed at once, filled below (see _instruction)
        found = self._cse.setdefault(key, out)
        if found is not out:
            return found
        dst = self.vreg(size, aligned=aligned)
        srcs = [self.source(col, lanes=read if read and i != 1 else None, identity=i in identity)
                for i, col in enumerate(cols)]
        self._computed(Inst(op, Dst(dst, (1 << size) - 1), srcs, False, self._pp(op), controls, self.span, read))
        out += [RegComp(dst, k) for k in range(size)]
        return out

    def raw(self, op: Op, dst: Dst | None, srcs: list[Src], **kwargs: object) -> Inst:
        """An instruction written as given (flow control, outputs, texkill, homes)."""
        return self.emit(Inst(op, dst, srcs, **kwargs))  # type: ignore[arg-type]


# The lane rules below test for literals with isinstance itself, not values.is_literal: they run
# for every lane of every instruction, and the call costs more than the test.
def _zero(c: Comp) -> bool:
    return isinstance(c, float) and c == 0.0


def _simplify(lane: tuple, fold: Callable[..., float] | None, rule: Callable[..., Comp | None] | None,
              sat: bool) -> Comp | None:
    """The result of one lane when it needs no instruction, else None. `fold`: the opcode's FOLD,
    `rule`: its _RULES unless saturated (looked up by the caller, once for all lanes)."""
    for c in lane:
        if not isinstance(c, float):
            break
    else:  # all literals
        if fold is not None:
            value = f32(fold(*lane))
            return min(max(value, 0.0), 1.0) if sat and not math.isnan(value) else (0.0 if sat else value)
    if rule is None:
        return None
    return rule(*lane)


def _has_literal(args: Sequence[Num]) -> bool:
    for a in args:
        for c in a:
            if isinstance(c, float):
                return True
    return False


def _add_rule(a: Comp, b: Comp) -> Comp | None:
    if isinstance(b, float) and b == 0.0:
        return a
    if isinstance(a, float) and a == 0.0:
        return b
    return None


def _mul_rule(a: Comp, b: Comp) -> Comp | None:
    for x, y in ((a, b), (b, a)):
        if isinstance(y, float):
            if y == 1.0:
                return x
            if y == -1.0:
                return -x if isinstance(x, float) else x.negated()
            if y == 0.0:
                return 0.0
    return None


def _mad_rule(a: Comp, b: Comp, c: Comp) -> Comp | None:
    return c if _zero(a) or _zero(b) else None


def _cmp_rule(a: Comp, b: Comp, c: Comp) -> Comp | None:
    if isinstance(a, float):
        return b if a >= 0 else c  # type: ignore[operator]
    if b == c:
        return b
    return None


# Lanes that simplify to an operand (x + 0, x * 1, x * 0, ...), by opcode; those whose rule needs a
# literal operand (a mov simplifies always, a cmp of equal choices too).
_LITERAL_RULES = frozenset({Op.ADD, Op.MUL, Op.MAD})
_RULES: dict[Op, Callable[..., Comp | None]] = {Op.MOV: lambda a: a, Op.ADD: _add_rule, Op.MUL: _mul_rule,
                                                 Op.MAD: _mad_rule, Op.CMP: _cmp_rule}
