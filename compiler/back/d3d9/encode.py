"""Allocated instructions to the D3D9 token stream (through compiler/d3d9_bytecode.py).

Order, as fxc writes it: the version token, the constant table comment, `def`/`defi` of the
literals, `dcl` of the inputs (registers in order) and of the samplers, the instructions, the end
token. A virtual swizzle becomes a physical one here: a component-wise instruction's lane k is the
destination's component offset + k; unused lanes repeat the one component read (a replicate, as
fxc prints `r0.x`) or, when several are read, keep their own component (fxc's `r0.xyzw`-style
fill), in ps_2_0 the first of the profile's swizzles that agrees with the lanes used.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

from ... import d3d9_bytecode as bc
from ...types import SamplerDim
from .asm import (
    COMPONENTWISE_OPS,
    REGTYPE,
    SCALAR_OPS,
    Fixed,
    Inst,
    Lit,
    Op,
    Src,
    VReg,
    mask_components,
    src_lanes,
)
from .builder import PS2_SWIZZLES

_TEXTURE_TYPES = {SamplerDim.D1: bc.TextureType.TEX_2D, SamplerDim.D2: bc.TextureType.TEX_2D,
                  SamplerDim.GENERIC: bc.TextureType.TEX_2D, SamplerDim.D3: bc.TextureType.VOLUME,
                  SamplerDim.CUBE: bc.TextureType.CUBE}
_USAGE = {"texcoord": bc.DeclUsage.TEXCOORD, "color": bc.DeclUsage.COLOR}
# modifier bits as plain ints: IntFlag arithmetic runs in Python, once per operand otherwise
_SATURATE = int(bc.ResultModifier.SATURATE)
_PARTIAL = int(bc.ResultModifier.PARTIAL_PRECISION)
_SOURCE_MODIFIER = {(False, False): int(bc.SourceModifier.NONE), (True, False): int(bc.SourceModifier.NEG),
                    (False, True): int(bc.SourceModifier.ABS), (True, True): int(bc.SourceModifier.ABSNEG)}


@dataclass
class Declarations:
    defs: list[tuple[int, tuple[float, float, float, float]]] = field(default_factory=list)
    defis: list[tuple[int, tuple[int, int, int, int]]] = field(default_factory=list)
    inputs: list = field(default_factory=list)  # lower.Input, in register order
    samplers: dict[int, SamplerDim] = field(default_factory=dict)


def encode(profile: str, code: list[Inst], decls: Declarations, ctab: list[int]) -> list[int]:
    sm3 = profile.startswith("ps_3")
    tokens = [bc.version_token(profile), *ctab]
    for number, values in decls.defs:
        tokens += [bc.instruction_token(Op.DEF, 5), bc.destination_token(bc.RegType.CONST, number),
                   *map(bc.float_token, values)]
    for number, ints in decls.defis:
        tokens += [bc.instruction_token(Op.DEFI, 5), bc.destination_token(bc.RegType.CONSTINT, number),
                   *(i & 0xFFFFFFFF for i in ints)]
    for inp in sorted(decls.inputs, key=lambda i: (i.reg.file.value, i.reg.number)):
        kind = REGTYPE[inp.reg.file]
        if sm3 and inp.usage in _USAGE:
            usage = bc.usage_token(_USAGE[inp.usage], inp.index)
        else:
            usage = bc.usage_token(0)
        mask = inp.mask if inp.usage != "vface" else 0xF
        if not sm3 and inp.usage == "color":
            mask = 0xF  # fxc declares a colour input whole
        tokens += [bc.instruction_token(Op.DCL, 2), usage, bc.destination_token(kind, inp.reg.number, mask=mask)]
    for number in sorted(decls.samplers):
        tokens += [bc.instruction_token(Op.DCL, 2), bc.sampler_decl_token(_TEXTURE_TYPES[decls.samplers[number]]),
                   bc.destination_token(bc.RegType.SAMPLER, number)]
    memo = _Tokens()
    for inst in code:
        tokens += instruction_tokens(inst, sm3, memo)
    tokens.append(bc.END_TOKEN)
    return tokens


class _Tokens:
    """The parameter tokens of one shader, each distinct one made once: a shader reads the same
    few registers (c0.x, r0) over and over, and a token costs several calls to make."""

    __slots__ = ("sources", "destinations")

    def __init__(self) -> None:
        self.sources: dict[tuple, int] = {}  # (kind, number, physical swizzle, neg, abs) -> token
        self.destinations: dict[tuple, int] = {}  # (kind, number, physical mask, sat, pp) -> token


_TEMP = bc.RegType.TEMP
_TEXKILL, _SINCOS = Op.TEXKILL, Op.SINCOS  # bound once: an enum member read off its class is an attribute call


def instruction_tokens(inst: Inst, sm3: bool, memo: _Tokens | None = None) -> list[int]:
    memo = memo if memo is not None else _Tokens()
    params: list[int] = []
    op = inst.op
    if op is _TEXKILL:
        reg, offset = _register(inst.srcs[0].reg)
        params.append(bc.destination_token(reg[0], reg[1], mask=0xF))
    else:
        dst = inst.dst
        dst_offset = 0
        if dst is not None:
            (kind, number), offset = _register(dst.reg)
            key = (kind, number, (dst.mask << offset) & 0xF, inst.sat, inst.pp)
            token = memo.destinations.get(key)
            if token is None:
                token = memo.destinations[key] = _dst_token(inst)
            params.append(token)
            if op in COMPONENTWISE_OPS:  # lane k writes the register's component offset + k
                dst_offset = offset
        srcs = inst.srcs
        if op is _SINCOS and sm3:
            srcs = srcs[:1]
        scalar = op in SCALAR_OPS
        sources = memo.sources
        for i, src in enumerate(srcs):
            (kind, number), src_offset = _register(src.reg)
            lanes = src_lanes(inst, i)
            if len(lanes) == 4 and not src_offset and not dst_offset and not scalar:
                swizzle = src.swz  # every lane read, nothing moved (_physical's first case, without its call)
            else:
                swizzle = _physical(src.swz, lanes, src_offset, dst_offset, scalar, sm3)
            key = (kind, number, swizzle, src.neg, src.abs)
            token = sources.get(key)
            if token is None:
                token = sources[key] = bc.source_token(kind, number, swizzle, _SOURCE_MODIFIER[(src.neg, src.abs)])
            params.append(token)
    return [bc.instruction_token(op, len(params), controls=inst.controls), *params]


def _register(reg: VReg | Fixed | Lit) -> tuple[tuple[int, int], int]:
    if isinstance(reg, VReg):
        assert reg.phys >= 0, f"{reg!r} was not allocated"
        return (_TEMP, reg.phys), reg.offset
    if isinstance(reg, Lit):
        raise AssertionError("a literal was not placed in a constant register")
    return (REGTYPE[reg.file], reg.number), 0


def _dst_token(inst: Inst) -> int:
    dst = inst.dst
    assert dst is not None
    (kind, number), offset = _register(dst.reg)
    modifiers = (_SATURATE if inst.sat else 0) | (_PARTIAL if inst.pp else 0)
    return bc.destination_token(kind, number, mask=(dst.mask << offset) & 0xF, modifiers=modifiers)


def physical_swizzle(inst: Inst, index: int, src: Src, sm3: bool) -> tuple[int, int, int, int]:
    """The token's swizzle: for each physical lane, the physical component it reads."""
    # the registers' offsets (callers have turned both registers into tokens: they are allocated)
    src_offset = src.reg.offset if isinstance(src.reg, VReg) else 0
    op = inst.op
    dst_offset = 0
    if op in COMPONENTWISE_OPS and inst.dst is not None and isinstance(inst.dst.reg, VReg):
        dst_offset = inst.dst.reg.offset
    return _physical(src.swz, src_lanes(inst, index), src_offset, dst_offset, op in SCALAR_OPS, sm3)


# A pure function of a small domain (a few hundred distinct questions over the library), asked
# for every operand of every instruction: remembered.
@functools.lru_cache(maxsize=4096)
def _physical(swz: tuple[int, int, int, int], lanes: tuple[int, ...], src_offset: int, dst_offset: int,
              scalar: bool, sm3: bool) -> tuple[int, int, int, int]:
    """physical_swizzle of a source with virtual swizzle `swz` read in `lanes`; `scalar`: the
    instruction is a scalar one (rcp, ...), which reads a replicate."""
    if len(lanes) == 4 and not src_offset and not dst_offset and not scalar:
        return tuple(swz)  # type: ignore[return-value]  # every lane read, nothing moved: what the general case below gives
    used = {k + dst_offset: src_offset + swz[k] for k in lanes}
    if scalar or len(set(used.values())) == 1:
        c = next(iter(used.values()))
        return (c, c, c, c)
    fill = tuple(used.get(p, p) for p in range(4))
    if sm3 or fill in PS2_SWIZZLES:
        return fill  # type: ignore[return-value]
    for pattern in PS2_SWIZZLES:
        if all(pattern[p] == c for p, c in used.items()):
            return pattern
    return fill  # type: ignore[return-value]  # not expressible: the validator reports it


__all__ = ["Declarations", "encode", "instruction_tokens", "physical_swizzle", "mask_components"]


def is_noop(inst: Inst, sm3: bool) -> bool:
    """A mov of a register's components onto themselves (what allocation can leave behind)."""
    if inst.op is not Op.MOV or inst.sat or inst.dst is None:
        return False
    src = inst.srcs[0]
    if src.neg or src.abs or isinstance(src.reg, Lit):
        return False
    (dkind, dnum), doff = _register(inst.dst.reg)
    (skind, snum), _ = _register(src.reg)
    if (dkind, dnum) != (skind, snum):
        return False
    swz = physical_swizzle(inst, 0, src, sm3)
    return all(swz[p] == p for p in range(4) if (inst.dst.mask << doff) >> p & 1)


def _swizzle_text(swz: tuple[int, int, int, int]) -> str:
    if swz == (0, 1, 2, 3):
        return ""
    if len(set(swz)) == 1:
        return "." + "xyzw"[swz[0]]
    return "." + "".join("xyzw"[c] for c in swz)


def physical_listing(code: list[Inst], sm3: bool, defs: list | None = None) -> str:
    """The allocated code as fxc's listing prints it (`mad r0.xy, r1, c0.x, -r2`)."""
    from .asm import mnemonic

    lines = [f"def c{n}, " + ", ".join(f"{v:.9g}" for v in values) for n, values in (defs or [])]
    depth = 0
    for inst in code:
        if inst.op in (Op.ENDIF, Op.ENDREP, Op.ENDLOOP, Op.ELSE):
            depth -= 1
        parts = []
        if inst.dst is not None:
            (kind, number), offset = _register(inst.dst.reg)
            mask = (inst.dst.mask << offset) & 0xF
            parts.append(bc.register_name(kind, number) + ("" if mask == 0xF else "." + "".join(
                "xyzw"[k] for k in range(4) if mask >> k & 1)))
        for i, src in enumerate(inst.srcs[:1] if inst.op is Op.SINCOS and sm3 else inst.srcs):
            (kind, number), _ = _register(src.reg)
            text = bc.register_name(kind, number)
            if inst.op is not Op.TEXKILL:
                text += _swizzle_text(physical_swizzle(inst, i, src, sm3))
            if src.abs:
                text += "_abs"
            parts.append(("-" if src.neg else "") + text)
        lines.append("  " * max(depth, 0) + f"{mnemonic(inst)} {', '.join(parts)}".rstrip())
        if inst.op in (Op.IF, Op.IFC, Op.REP, Op.LOOP, Op.ELSE):
            depth += 1
    return "\n".join(lines)
