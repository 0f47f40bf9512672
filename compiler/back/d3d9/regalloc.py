"""Register allocation: every virtual register gets a physical temporary and a component offset.

Liveness is per component: a component is busy from the instruction that first writes it to
the last one that reads it (a value read and another written by the same instruction may share
a component). A component referenced inside a loop and outside it, or read in the loop before
it is written there, stays busy for the whole loop. Virtual registers are then placed in order
of their first write, first fit: scalars and short vectors pack into the free components of a
register, as fxc packs them (ps_3_0 moves components anywhere with its arbitrary swizzles;
ps_2_0's vectors keep their components at x, y, z, w, so only scalars move). Past the profile's
temporaries this is fxc's X4505.
"""

from __future__ import annotations

from .asm import ALL_LANES, Inst, Op, VReg, lanes_reader, mask_components, src_lanes

DISTINCT_DST_OPS = frozenset({Op.NRM, Op.CRS, Op.SINCOS})  # dst may not be a source's register
TEXTURE_OPS = frozenset({Op.TEX, Op.TEXLDD, Op.TEXLDL})


class AllocationError(Exception):
    def __init__(self, needed: int) -> None:
        super().__init__(f"{needed} temporaries")
        self.needed = needed


def reads(inst: Inst) -> list[tuple[VReg, int]]:
    """The components of virtual registers `inst` reads, one entry per lane that reads one
    (dead-code elimination counts these for every instruction of each of its passes)."""
    out: list[tuple[VReg, int]] = []
    common = lanes_reader(inst)
    for i, src in enumerate(inst.srcs):
        reg = src.reg
        if reg.__class__ is VReg:
            swz = src.swz
            for k in common if common is not None else src_lanes(inst, i):
                out.append((reg, swz[k]))  # type: ignore[arg-type]
    return out


def references(inst: Inst) -> tuple[list[tuple[VReg, int]], list[tuple[VReg, int]]]:
    """(components read, components written) of the virtual registers `inst` touches."""
    dst = inst.dst
    if dst is not None and dst.reg.__class__ is VReg:
        return reads(inst), [(dst.reg, k) for k in mask_components(dst.mask)]  # type: ignore[misc]
    return reads(inst), []


Spans = list  # per component of a register: [first reference, last reference], or None if never referenced


def intervals(code: list[Inst]) -> dict[VReg, Spans]:
    """register -> its components' spans ([first reference, last reference]), loops accounted for.
    Gathered by register, which is what allocation places: one lookup per operand, not one per
    (register, component) pair."""
    spans: dict[VReg, Spans] = {}
    loops = _loops(code)
    refs: dict[tuple[VReg, int], list[tuple[int, bool]]] = {}  # every reference: only loops need them
    for at, inst in enumerate(code):
        common = lanes_reader(inst)
        for i, src in enumerate(inst.srcs):
            reg = src.reg
            if reg.__class__ is VReg:
                lanes = common if common is not None else src_lanes(inst, i)
                comps = spans.get(reg)  # type: ignore[call-overload]
                if comps is None:
                    comps = spans[reg] = [None, None, None, None]  # type: ignore[index]
                swz = src.swz
                for k in lanes:
                    c = swz[k]
                    span = comps[c]
                    if span is None:
                        comps[c] = [at, at]
                    else:  # references come in program order: the last one ends the span
                        span[1] = at
                    if loops:
                        refs.setdefault((reg, c), []).append((at, True))  # type: ignore[arg-type]
        dst = inst.dst
        if dst is not None and (reg := dst.reg).__class__ is VReg:
            comps = spans.get(reg)  # type: ignore[call-overload]
            if comps is None:
                comps = spans[reg] = [None, None, None, None]  # type: ignore[index]
            for c in mask_components(dst.mask):
                span = comps[c]
                if span is None:
                    comps[c] = [at, at]
                else:
                    span[1] = at
                if loops:
                    refs.setdefault((reg, c), []).append((at, False))  # type: ignore[arg-type]
    for start, end in loops:
        for (reg, c), rs in refs.items():
            inside = [(p, r) for p, r in rs if start < p < end]
            if not inside:
                continue
            outside = any(not start <= p <= end for p, _ in rs)
            read_first = min(inside)[1]
            if outside or read_first:
                span = spans[reg][c]
                span[0] = min(span[0], start)
                span[1] = max(span[1], end)
    return spans


def _loops(code: list[Inst]) -> list[tuple[int, int]]:
    """(rep/loop index, endrep/endloop index) of every loop, innermost first."""
    stack: list[int] = []
    found = []
    for at, inst in enumerate(code):
        op = inst.op
        if op in _LOOP_OPENERS:
            stack.append(at)
        elif op in _LOOP_CLOSERS and stack:
            found.append((stack.pop(), at))
    return found


# sets built once: a tuple display of enum members in the loop above is built anew per instruction
_LOOP_OPENERS = frozenset({Op.REP, Op.LOOP})
_LOOP_CLOSERS = frozenset({Op.ENDREP, Op.ENDLOOP})


def allocate(code: list[Inst], sm3: bool, limit: int) -> int:
    """Assign `phys`/`offset` to every VReg in `code`; returns the temporaries used.
    Raises AllocationError when more than `limit` would be needed.

    ps_2_0 also limits dependent texture reads to the third order, and a texld's order depends on
    the register it reads its coordinate from and writes: one that held a value derived from an
    earlier texture read makes it one order higher (the texld reference's definition). So there
    the coordinates and results of texture reads go to the register whose earlier contents depend
    on texture reads least (a fresh one while the profile has some), as fxc's blurs keep their taps
    in separate registers; should that run out of registers, the plain first-fit placement is used."""
    # what both tries place, found once (placement only reads it)
    facts = _Facts(code, sm3)
    if not sm3:
        try:
            return _allocate(facts, limit, texture_aware=True)
        except AllocationError:
            pass
    return _allocate(facts, limit, texture_aware=False)


class _Facts:
    """What placement needs to know of the code, gathered in one walk after the intervals:
    each register's components' spans and first reference, the registers an instruction's
    result must not share a register with, and (ps_2_0) the writers of each register and the
    coordinates and results of texture reads."""

    def __init__(self, code: list[Inst], sm3: bool) -> None:
        self.vregs: dict[int, VReg] = {}
        self.start_of: dict[int, int] = {}
        self.wanted_of: dict[int, list[tuple[int, list[int]]]] = {}  # vreg id -> (component, span) of each, by component
        for reg, comps in intervals(code).items():
            vid = reg.id
            wanted = []
            start = None
            for k in ALL_LANES:
                span = comps[k]
                if span is not None:
                    wanted.append((k, span))
                    if start is None or span[0] < start:
                        start = span[0]
            self.vregs[vid] = reg
            self.start_of[vid] = start  # type: ignore[assignment]
            self.wanted_of[vid] = wanted
        self.distinct: dict[int, set[int]] = {}  # vreg id -> vreg ids it must not share a register with
        self.writers: dict[int, list[Inst]] = {}
        self.sensitive: set[int] = set()  # coordinates and results of texture reads
        for inst in code:
            op = inst.op
            dst = inst.dst
            if not sm3 and op in TEXTURE_OPS:
                self.sensitive.update(r.id for r in (inst.srcs[0].reg, dst.reg if dst else None) if isinstance(r, VReg))
            if dst is None or dst.reg.__class__ is not VReg:
                continue
            if op in DISTINCT_DST_OPS:
                self.distinct.setdefault(dst.reg.id, set()).update(  # type: ignore[union-attr]
                    s.reg.id for s in inst.srcs if isinstance(s.reg, VReg))
            if not sm3:
                self.writers.setdefault(dst.reg.id, []).append(inst)  # type: ignore[union-attr]


def _allocate(facts: _Facts, limit: int, texture_aware: bool) -> int:
    vregs, start_of, wanted_of, distinct = facts.vregs, facts.start_of, facts.wanted_of, facts.distinct
    writers, sensitive = facts.writers, (facts.sensitive if texture_aware else _NONE)
    busy: list[list[_Slot]] = []  # register -> component -> what occupies it
    level: dict[int, int] = {}  # vreg id -> highest order of the texture reads its value depends on
    tainted: list[int] = []  # register -> highest level of the values it held (-1: none from textures)
    used = 0
    # the levels steer only where texture operands go: none need computing after the last is placed
    steering = len(sensitive)
    for start, vid in sorted((start, vid) for vid, start in start_of.items()):
        reg = vregs[vid]
        wanted = wanted_of[vid]
        size = max(wanted[-1][0] + 1, reg.size)
        offsets = _ALIGNED if reg.aligned else _OFFSETS[size]
        avoid = {vregs[o].phys for o in distinct[vid] if o in vregs} if vid in distinct else _NONE
        phys = 0
        offset = None
        if vid in sensitive:
            steering -= 1
            candidates = [(p, o) for p in range(min(len(busy) + 1, limit))
                          if (o := _fits(busy, p, wanted, offsets, avoid, start)) is not None]
            if candidates:
                phys, offset = min(candidates, key=lambda c: (tainted[c[0]] if c[0] < len(tainted) else -1, c[0]))
        while offset is None and (offset := _fits(busy, phys, wanted, offsets, avoid, start)) is None:
            phys += 1
        if phys == len(busy):
            busy.append([_Slot(), _Slot(), _Slot(), _Slot()])
            tainted.append(-1)
        slots = busy[phys]
        for k, span in wanted:
            slots[offset + k].add(span)
        reg.phys, reg.offset = phys, offset
        if texture_aware and steering:  # the levels only steer where texture reads go
            level[vid] = _level(writers.get(vid, []), level, tainted[phys], len(wanted) < 4)
            tainted[phys] = max(tainted[phys], level[vid])
        if phys >= used:
            used = phys + 1
    if used > limit:
        raise AllocationError(used)
    return used


def _level(writes: list[Inst], level: dict[int, int], register: int, partial: bool) -> int:
    """The dependent-read level of a value (what the validator will count), from what wrote it
    and what its register held before (kept by writes that leave components untouched)."""
    result = register if partial else -1
    for inst in writes:
        if inst.op in TEXTURE_OPS:
            coord = inst.srcs[0].reg
            order = max(1, level.get(coord.id, -1) + 1) if isinstance(coord, VReg) else 0
            if register >= 0:
                order = max(order, register + 1)
            result = max(result, order)
        else:
            for s in inst.srcs:  # (a loop, not max() of a list built per write)
                if s.reg.__class__ is VReg:
                    value = level.get(s.reg.id, -1)
                    if value > result:
                        result = value
    return result


class _Slot:
    """One component of a physical register: the intervals placed on it. Placement goes in order
    of first write, so an interval usually starts after everything already there has ended: the
    latest end and the set of starts answer that without a scan."""

    __slots__ = ("intervals", "latest", "starts")

    def __init__(self) -> None:
        self.intervals: list[tuple[int, int]] = []
        self.latest = -1
        self.starts: set[int] = set()

    def add(self, span: list[int]) -> None:
        s, e = span
        self.intervals.append((s, e))
        if e > self.latest:
            self.latest = e
        self.starts.add(s)


_ALIGNED = (0,)
_OFFSETS = {size: tuple(range(0, 4 - size + 1)) for size in range(1, 5)}  # where a vector of `size` may start
_NONE: frozenset[int] = frozenset()


def _fits(busy: list[list[_Slot]], phys: int, wanted: list[tuple[int, list[int]]], offsets: tuple[int, ...],
          avoid: set[int] | frozenset[int], start: int) -> int | None:
    """The first offset in register `phys` where every wanted (component, span) is free, or None.
    `start`: the first write of the register being placed (see _clear). A span may not start
    where another does; it fits at once where it starts after everything there ended (the
    common answer, without a call: this runs for every register tried for every virtual
    register); else it must overlap none of the intervals there."""
    if phys in avoid:
        return None
    if phys == len(busy):
        return offsets[0]
    slots = busy[phys]
    for off in offsets:
        for k, span in wanted:
            slot = slots[off + k]
            s = span[0]
            if s in slot.starts:
                break
            if slot.latest > s and not _clear(slot, span, start):
                break
        else:
            return off
    return None


def _clear(slot: _Slot, span: list[int], now: int) -> bool:
    """Whether `span` overlaps none of the slot's intervals (those that end by `now`, the first
    write of the register being placed, go first: no later placement starts before it)."""
    s, e = span
    if len(slot.intervals) > 8:
        slot.intervals = [iv for iv in slot.intervals if iv[1] > now]
    # a plain loop, not any() of a generator: this scan is the allocator's innermost loop, and the
    # generator's frame makes the whole allocation a fifth slower
    for s2, e2 in slot.intervals:  # noqa: SIM110
        if s < e2 and s2 < e:
            return False
    return True
