"""Literal vectors to `def` constant registers, packed four components to a register.

Literals go to the float registers no uniform uses, after the highest uniform register first
(as fxc places them), then into any gaps below. The literals one instruction reads are placed in
one register where they fit, because an instruction may read only one constant register (the
read-port rule; legalize.py moves the rest). A value already defined is reused, through the
negate modifier too (-0.5 reads 0.5's component). In ps_2_0 a vector literal keeps its
components in lane order (or one of the profile's swizzles); in ps_3_0 any arrangement works.
"""

from __future__ import annotations

import struct

from .asm import ALL_LANES, Dst, File, Fixed, Inst, Lit, Op, Src, src_lanes
from .builder import PS2_SWIZZLES, legal_swizzle


class ConstantsExhausted(Exception):
    """The literals need more constant registers than the profile has left after the user's."""


_FLOAT = struct.Struct("<f")
_UINT = struct.Struct("<I")
_FLOAT4 = struct.Struct("<4f")
_UINT4 = struct.Struct("<4I")


def float32_bits(v: float) -> int:
    return _UINT.unpack(_FLOAT.pack(v))[0]


class Pool:
    def __init__(self, free: list[int], sm3: bool) -> None:
        self.free = free  # registers literals may take, in the order to take them
        self.sm3 = sm3
        self.regs: list[tuple[int, list[int | None]]] = []  # (register, slot bit patterns)

    def _new(self) -> tuple[int, list[int | None]]:
        if not self.free:
            raise ConstantsExhausted
        entry = (self.free.pop(0), [None, None, None, None])
        self.regs.append(entry)
        return entry

    def place(self, needs: list[dict[int, int]], identity: list[bool]) -> list[tuple[int, tuple[int, ...], bool]]:
        """Registers and swizzles for literal sources (lane -> the value's float32 bits), all in one
        register if possible."""
        if len(needs) == 1 and not identity[0] and len(set(needs[0].values())) == 1:
            return [self._place_scalar(next(iter(needs[0].values())))]
        for entry in self.regs:
            found = self._fit_all(entry, needs, identity)
            if found is not None:
                return found
        if len(needs) > 1 or self.regs:
            entry = self._new_or_none()
            if entry is not None:
                found = self._fit_all(entry, needs, identity)
                if found is not None:
                    return found
                self.regs.remove(entry)
                self.free.insert(0, entry[0])
        return [self._place_one(n, i) for n, i in zip(needs, identity, strict=True)]

    def _place_scalar(self, v: int) -> tuple[int, tuple[int, ...], bool]:
        """What place gives one source reading one value (most literals: a scalar's replicate),
        without its trial copies: the first register holding the value, its negation, or a free
        slot, in that order for each register; else a new register."""
        negated = v ^ 0x80000000
        for number, slots in self.regs:
            for neg, pattern in ((False, v), (True, negated)):
                if pattern in slots:
                    k = slots.index(pattern)
                    return number, (k, k, k, k), neg
            if None in slots:
                k = slots.index(None)
                slots[k] = v
                return number, (k, k, k, k), False
        number, slots = self._new()  # ConstantsExhausted where none is left
        slots[0] = v
        return number, (0, 0, 0, 0), False

    def _new_or_none(self) -> tuple[int, list[int | None]] | None:
        try:
            return self._new()
        except ConstantsExhausted:
            return None

    def _place_one(self, need: dict[int, int], identity: bool) -> tuple[int, tuple[int, ...], bool]:
        for entry in self.regs:
            found = self._fit_all(entry, [need], [identity])
            if found is not None:
                return found[0]
        entry = self._new()
        found = self._fit_all(entry, [need], [identity])
        assert found is not None
        return found[0]

    def _fit_all(self, entry, needs, identity) -> list[tuple[int, tuple[int, ...], bool]] | None:
        number, slots = entry
        trial = list(slots)
        out = []
        for need, ident in zip(needs, identity, strict=True):
            fit = self._fit(trial, need, ident)
            if fit is None:
                return None
            swz, neg = fit
            out.append((number, swz, neg))
        slots[:] = trial
        return out

    def _fit(self, slots: list[int | None], need: dict[int, int], identity: bool) -> tuple[tuple[int, ...], bool] | None:
        """A swizzle reading `need` (lane -> bits) from these slots (filling free ones), or None."""
        lanes = sorted(need)
        values = need
        distinct = set(values.values())
        if len(distinct) == 1 and not identity:
            v = next(iter(distinct))
            for neg, pattern in ((False, v), (True, v ^ 0x80000000)):
                if pattern in slots:
                    k = slots.index(pattern)
                    return (k, k, k, k), neg
            if None in slots:
                k = slots.index(None)
                slots[k] = v
                return (k, k, k, k), False
            return None
        patterns = [(0, 1, 2, 3)] if identity else PS2_SWIZZLES if not self.sm3 else None
        if patterns is not None:
            # each pattern tried on a copy of the slots: every lane's value goes to the slot the
            # pattern reads it from, which must be free or hold it already (a plain loop, not all()
            # of a generator calling a helper per lane: ps_2_0 tries up to eight patterns for
            # every vector literal)
            for p in patterns:
                trial = list(slots)
                for lane in lanes:
                    k = p[lane]
                    have = trial[k]
                    if have is None:
                        trial[k] = values[lane]
                    elif have != values[lane]:
                        break
                else:
                    slots[:] = trial
                    return p, False
            return None
        swz = [0, 1, 2, 3]
        trial = list(slots)
        for lane in lanes:
            v = values[lane]
            if v in trial:
                swz[lane] = trial.index(v)
            elif None in trial:
                k = trial.index(None)
                trial[k] = v
                swz[lane] = k
            else:
                return None
        slots[:] = trial
        return tuple(swz), False

    def defs(self) -> list[tuple[int, tuple[float, float, float, float]]]:
        out = []
        for number, slots in sorted(self.regs):
            # the register's four bit patterns as float32 values at once (one pack, not one per slot)
            values = _FLOAT4.unpack(_UINT4.pack(*[s if s is not None else 0 for s in slots]))
            out.append((number, values))
        return out


def place_literals(code: list[Inst], free: list[int], sm3: bool) -> list[tuple[int, tuple[float, float, float, float]]]:
    """Rewrite every literal source into a constant register with a swizzle; returns the defs.
    Raises ConstantsExhausted when the free registers run out."""
    pool = Pool(free, sm3)
    registers: dict[int, Fixed] = {}  # one Fixed per constant register: equal operands, one object
    for inst in code:
        srcs = inst.srcs
        for s in srcs:  # most instructions read no literal: a loop finds that without building a list
            if s.reg.__class__ is Lit:
                break
        else:
            continue
        literal = [i for i, s in enumerate(srcs) if s.reg.__class__ is Lit]
        needs, identity, read = [], [], []
        for i in literal:
            lanes = src_lanes(inst, i)  # once: the rewrite below reads the same lanes
            read.append(lanes)
            whole = _whole_register(inst, i, sm3)
            values = srcs[i].reg.values  # type: ignore[union-attr]
            # as bits, once: each register tried compares them with its slots
            needs.append({lane: float32_bits(values[lane]) for lane in (ALL_LANES if whole else lanes)})
            identity.append(whole)
        placed = pool.place(needs, identity)
        for i, lanes, (number, swz, neg) in zip(literal, read, placed, strict=True):
            src = srcs[i]
            assert legal_swizzle(swz, lanes, sm3)
            reg = registers.get(number)
            if reg is None:
                reg = registers[number] = Fixed(_CONST, number)
            srcs[i] = Src(reg, swz, src.neg != neg, src.abs)  # type: ignore[arg-type]
    return pool.defs()


def _whole_register(inst: Inst, index: int, sm3: bool) -> bool:
    """Sources that must be a constant register exactly as defined: the sincos constants of
    ps_2_0, and an output written from a literal in ps_2_0 (oC# takes no swizzle)."""
    if sm3:
        return False
    if inst.op is _SINCOS and index > 0:
        return True
    return inst.op is _MOV and isinstance(inst.dst, Dst) and isinstance(inst.dst.reg, Fixed) \
        and inst.dst.reg.file in _OUTPUTS


# bound once (this runs for every literal operand): an enum member read off its class is an attribute call
_CONST, _SINCOS, _MOV = File.CONST, Op.SINCOS, Op.MOV
_OUTPUTS = frozenset({File.COLOROUT, File.DEPTHOUT})
