"""The read-port rules, applied after literals have their registers.

An instruction may read only one constant register (`mad r0, r0, c0, c1` is invalid, in ps_2_0 and
ps_3_0 alike; ps_2_0's sincos constants excepted), that one at most twice in ps_2_0; ps_2_0 reads
at most one input register (t# or v#, once), ps_3_0 one v# (any number of times). A texture
coordinate must be a temporary or an input, never a constant. Each extra operand is copied into a
temporary first, as fxc does (`mov r1.w, c4.x` before the `mad`); one copy serves every later
instruction that needs the same operand, up to the next flow-control instruction.
"""

from __future__ import annotations

from collections.abc import Callable

from .asm import FLOW_OPS, IDENTITY, TEXTURE_READ_OPS, Dst, File, Fixed, Inst, Op, Src, VReg, src_lanes

_INPUTS = (File.TEXCOORD, File.INPUT)


def legalize(code: list[Inst], sm3: bool, new_vreg: Callable[[int, bool], VReg]) -> list[Inst]:
    out: list[Inst] = []
    copies: dict[tuple, VReg] = {}
    for inst in code:
        op = inst.op
        if op in FLOW_OPS:
            copies.clear()
        if op not in TEXTURE_READ_OPS:
            # one source, or fewer than two of constant or input registers, breaks no read-port
            # rule (_operands_to_copy's first answers, without its call: most instructions)
            srcs = inst.srcs
            fixed = 0
            if len(srcs) >= 2:
                for s in srcs:  # (a plain count: sum() of a generator measured 2.7x slower)
                    if s.reg.__class__ is Fixed:
                        fixed += 1
            if fixed < 2:
                out.append(inst)
                continue
        for index in _operands_to_copy(inst, sm3):
            src = inst.srcs[index]
            lanes = src_lanes(inst, index)
            size = max(lanes) + 1
            key = (src.reg, tuple(src.swz[k] for k in lanes), tuple(lanes))
            reg = copies.get(key)
            if reg is None:
                reg = new_vreg(size, len({src.swz[k] for k in lanes}) > 1)
                mask = sum(1 << k for k in lanes)
                out.append(Inst(Op.MOV, Dst(reg, mask), [Src(src.reg, src.swz)], span=inst.span))
                copies[key] = reg
            inst.srcs[index] = Src(reg, IDENTITY, src.neg, src.abs)
        out.append(inst)
    return out


def _operands_to_copy(inst: Inst, sm3: bool) -> list[int]:
    if inst.op is Op.TEXKILL or inst.op in (Op.REP, Op.LOOP, Op.IF):
        return []
    srcs = inst.srcs
    if inst.op not in TEXTURE_READ_OPS and [s.reg.__class__ for s in srcs].count(Fixed) < 2:
        return []  # the port rules below need two reads of constant or input registers
    checked = range(1) if inst.op is Op.SINCOS and not sm3 else range(len(srcs))
    copy: list[int] = []
    if inst.op in (Op.TEX, Op.TEXLDL, Op.TEXLDD):
        copy += [i for i in (0, 2, 3) if i < len(srcs) and isinstance(srcs[i].reg, Fixed)
                 and srcs[i].reg.file is File.CONST]
    consts = [i for i in checked if isinstance(srcs[i].reg, Fixed) and srcs[i].reg.file is File.CONST and i not in copy]
    if consts:
        keep = max(consts, key=lambda i: sum(srcs[j].reg == srcs[i].reg for j in consts))
        extra = [i for i in consts if srcs[i].reg != srcs[keep].reg]
        same = [i for i in consts if srcs[i].reg == srcs[keep].reg]
        if not sm3 and len(same) > 2:
            extra += same[2:]
        copy += extra
    inputs = [i for i in checked if isinstance(srcs[i].reg, Fixed) and srcs[i].reg.file in _INPUTS]
    if inputs:
        if sm3:
            first = srcs[inputs[0]].reg
            copy += [i for i in inputs if srcs[i].reg != first]
        else:
            copy += inputs[1:]
    return sorted(set(copy))
