"""The D3D9 back end's own instruction IR: D3D9 instructions over virtual registers.

Lowering (lower*.py) writes a flat list of `Inst` in program order, flow control included as
instructions (`if`, `rep`, `break`, ...). Temporaries are `VReg`s (1 to 4 components, no
physical register yet); constants are `Fixed` registers (uniforms at their declared registers,
inputs, samplers, outputs) or `Lit` vectors (literals, given a `def` register by literals.py).
The peephole pass rewrites the list, regalloc.py gives every VReg a register and a component
offset, encode.py turns it into tokens.

Swizzles are virtual: `Src.swz[k]` is the component of the source register that *lane* k reads,
counted in that register's own components (a VReg's, before its offset is known). Which lanes an
instruction has depends on the opcode (`lanes_of`): component-wise instructions have one lane per
destination component (lane k computes destination component k), the others read fixed lanes
(dp3 reads lanes 0-2, texld its coordinate's lanes, rcp lane 0) whatever they write.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from ... import d3d9_bytecode as bc
from ...source import Span

Op = bc.Op
XYZW = "xyzw"


class File(enum.Enum):
    """The register files of a D3D9 pixel shader, as this back end sees them."""

    TEMP = "r"
    CONST = "c"  # float constant registers (uniforms, and literals once they are placed)
    TEXCOORD = "t"  # ps_2_0 texture coordinate inputs
    INPUT = "v"  # ps_2_0 colour inputs, every ps_3_0 input
    SAMPLER = "s"
    MISC = "misc"  # vPos (0), vFace (1)
    COLOROUT = "oC"
    DEPTHOUT = "oDepth"
    CONSTINT = "i"
    CONSTBOOL = "b"
    LOOP = "aL"

    # Members are singletons compared by identity, so identity hashing agrees with equality; Enum's
    # own __hash__ (of the name, in Python) is slow, and every Fixed register in every CSE key and
    # operand set hashes its file.
    __hash__ = object.__hash__


REGTYPE = {
    File.TEMP: bc.RegType.TEMP,
    File.CONST: bc.RegType.CONST,
    File.TEXCOORD: bc.RegType.TEXTURE,
    File.INPUT: bc.RegType.INPUT,
    File.SAMPLER: bc.RegType.SAMPLER,
    File.MISC: bc.RegType.MISCTYPE,
    File.COLOROUT: bc.RegType.COLOROUT,
    File.DEPTHOUT: bc.RegType.DEPTHOUT,
    File.CONSTINT: bc.RegType.CONSTINT,
    File.CONSTBOOL: bc.RegType.CONSTBOOL,
    File.LOOP: bc.RegType.LOOP,
}


@dataclass(eq=False, slots=True)
class VReg:
    """A virtual temporary of `size` components. `aligned`: its components must sit at x, y, z, w
    of the physical register in order (results of fixed-lane instructions such as texld, sincos,
    nrm; every vector in ps_2_0, whose swizzles cannot move components around)."""

    id: int
    size: int
    aligned: bool = False
    home: bool = False  # a variable's register across flow control: written more than once
    phys: int = -1  # filled in by the register allocator
    offset: int = 0

    def __repr__(self) -> str:
        if self.phys >= 0:
            return f"r{self.phys}" + ("" if self.offset == 0 and self.size == 4 else f"@{self.offset}")
        return f"v{self.id}"


@dataclass(slots=True, unsafe_hash=True)  # immutable: see VALUE_CLASSES
class Fixed:
    """A register with a number of its own: c3, t0, v1, s0, oC0, vPos, i0, b2, aL."""

    file: File
    number: int

    def __repr__(self) -> str:
        return bc.register_name(REGTYPE[self.file], self.number)


@dataclass(slots=True, unsafe_hash=True)  # immutable: see VALUE_CLASSES
class Lit:
    """Literal values, one per lane (lanes an instruction does not read hold whatever)."""

    values: tuple[float, float, float, float]

    def __repr__(self) -> str:
        return "(" + ", ".join(_num(v) for v in self.values) + ")"


Reg = VReg | Fixed
Operand = VReg | Fixed | Lit
IDENTITY = (0, 1, 2, 3)


@dataclass(slots=True, unsafe_hash=True)  # immutable: see VALUE_CLASSES
class Src:
    reg: Operand
    swz: tuple[int, int, int, int] = IDENTITY
    neg: bool = False
    abs: bool = False

    def __repr__(self) -> str:
        text = repr(self.reg)
        if not isinstance(self.reg, Lit) and self.swz != IDENTITY:
            text += "." + "".join(XYZW[c] for c in self.swz)
        if self.abs:
            text = f"|{text}|"
        return f"-{text}" if self.neg else text

    def negated(self) -> Src:
        return Src(self.reg, self.swz, not self.neg, self.abs)


@dataclass(slots=True)
class Dst:
    reg: Reg
    mask: int  # bit k: component k of the register (a VReg's own components)

    def __repr__(self) -> str:
        size = self.reg.size if isinstance(self.reg, VReg) else 4
        full = (1 << size) - 1
        return repr(self.reg) + ("" if self.mask == full else "." + components_text(self.mask))


@dataclass(eq=False, slots=True)
class Inst:
    op: Op
    dst: Dst | None = None
    srcs: list[Src] = field(default_factory=list)
    sat: bool = False
    pp: bool = False
    controls: int = 0  # texld variant (texldp, texldb), comparison of ifc/breakc
    span: Span | None = None
    read: tuple[int, ...] = ()  # texture reads: the coordinate lanes used (2D: x, y; texldp: x, y, w)

    def __repr__(self) -> str:
        name = mnemonic(self)
        parts = ([repr(self.dst)] if self.dst is not None else []) + [repr(s) for s in self.srcs]
        return f"{name} {', '.join(parts)}".rstrip()


def components_text(mask: int) -> str:
    return "".join(XYZW[k] for k in range(4) if mask >> k & 1)


_MASK_COMPONENTS = tuple(tuple(k for k in range(4) if mask >> k & 1) for mask in range(16))


def mask_components(mask: int) -> tuple[int, ...]:
    # From a table: this runs for every operand of every instruction in several passes.
    if 0 <= mask < 16:
        return _MASK_COMPONENTS[mask]
    return tuple(k for k in range(4) if mask >> k & 1)


def _num(v: float) -> str:
    return f"{v:g}"


_COMPARISON_SUFFIX = {bc.Comparison.GT: "_gt", bc.Comparison.EQ: "_eq", bc.Comparison.GE: "_ge",
                      bc.Comparison.LT: "_lt", bc.Comparison.NE: "_ne", bc.Comparison.LE: "_le"}
# an `ifc` comparison and its negation (the if's sides swapped): gt/le, eq/ne, ge/lt
INVERSE_COMPARISON = {bc.Comparison.GT: bc.Comparison.LE, bc.Comparison.LE: bc.Comparison.GT,
                      bc.Comparison.EQ: bc.Comparison.NE, bc.Comparison.NE: bc.Comparison.EQ,
                      bc.Comparison.GE: bc.Comparison.LT, bc.Comparison.LT: bc.Comparison.GE}


def mnemonic(inst: Inst) -> str:
    """fxc's listing name of an instruction, modifiers included (texldp, if_lt, mad_sat)."""
    name = bc.OPS[inst.op].mnemonic
    if inst.op is Op.TEX:
        name = {bc.TEXLD_PROJECT: "texldp", bc.TEXLD_BIAS: "texldb"}.get(inst.controls, "texld")
    elif inst.op in (Op.IFC, Op.BREAKC):
        name += _COMPARISON_SUFFIX[bc.Comparison(inst.controls)]
    return name + ("_sat" if inst.sat else "") + ("_pp" if inst.pp else "")


# --------------------------------------------------------------------------- lanes
class Lanes(enum.Enum):
    COMPONENTWISE = "componentwise"  # lane k writes destination component k
    SCALAR = "scalar"  # reads lane 0 of each source; the result is replicated to the mask
    FIXED = "fixed"  # reads fixed lanes (dp3: 0-2); writes either a replicated scalar or fixed lanes


COMPONENTWISE_OPS = frozenset({Op.MOV, Op.ADD, Op.MUL, Op.MAD, Op.MIN, Op.MAX, Op.FRC, Op.ABS, Op.CMP,
                               Op.LRP, Op.DSX, Op.DSY})
SCALAR_OPS = frozenset({Op.RCP, Op.RSQ, Op.EXP, Op.LOG, Op.POW})
# fixed-lane instructions whose result components are positional (must be at x, y, z, w)
POSITIONAL_RESULT_OPS = frozenset({Op.NRM, Op.CRS, Op.SINCOS, Op.TEX, Op.TEXLDD, Op.TEXLDL})
FLOW_OPS = frozenset({Op.IF, Op.IFC, Op.ELSE, Op.ENDIF, Op.REP, Op.ENDREP, Op.LOOP, Op.ENDLOOP,
                      Op.BREAK, Op.BREAKC, Op.BREAKP})
# Instructions the result modifier _sat may be put on (texture reads and flow control may not).
SATURABLE_OPS = COMPONENTWISE_OPS | SCALAR_OPS | frozenset({Op.DP3, Op.DP4, Op.DP2ADD, Op.NRM, Op.CRS, Op.SINCOS})


def lanes_of(op: Op) -> Lanes:
    if op in COMPONENTWISE_OPS:
        return Lanes.COMPONENTWISE
    if op in SCALAR_OPS:
        return Lanes.SCALAR
    return Lanes.FIXED


ALL_LANES = (0, 1, 2, 3)
# The lanes each source of a fixed-lane instruction reads, by source index (the last entry serves
# any later source): a table, since every pass asks this for every operand.
_FIXED_SRC_LANES: dict[Op, tuple[tuple[int, ...], ...]] = {
    **{op: ((0,),) for op in SCALAR_OPS},
    Op.DP3: ((0, 1, 2),), Op.DP4: (ALL_LANES,), Op.DP2ADD: ((0, 1), (0, 1), (0,)), Op.NRM: ((0, 1, 2),),
    Op.CRS: ((0, 1, 2),), Op.SINCOS: ((0,), ALL_LANES), Op.TEXKILL: (ALL_LANES,),
    **{op: ((0,),) for op in (Op.IFC, Op.BREAKC, Op.BREAKP)},
    # b#, i# and aL take no swizzle: all lanes, so that the token's is .xyzw, as fxc writes them
    # (its listings show `if b0`, `rep i0`; .xxxx would list as `if b0.x`)
    **{op: (ALL_LANES,) for op in (Op.IF, Op.REP, Op.LOOP)},
}
TEXTURE_READ_OPS = frozenset({Op.TEX, Op.TEXLDD, Op.TEXLDL})


def src_lanes(inst: Inst, index: int) -> tuple[int, ...]:
    """The lanes source `index` of `inst` is read in (before register allocation)."""
    op = inst.op
    if op in COMPONENTWISE_OPS:
        return _MASK_COMPONENTS[inst.dst.mask] if inst.dst is not None else ALL_LANES
    fixed = _FIXED_SRC_LANES.get(op)
    if fixed is not None:
        return fixed[index] if index < len(fixed) else fixed[-1]
    if op in TEXTURE_READ_OPS:
        return ALL_LANES if index == 1 else tuple(inst.read or (0, 1))
    return ALL_LANES


def lanes_reader(inst: Inst) -> tuple[int, ...] | None:
    """The lanes every source of `inst` is read in, where they are the same for all (component-wise
    instructions, most of the code: the destination's lanes; texkill: all four); else None, and
    src_lanes tells each. For the passes that visit every operand: one lookup per instruction."""
    op = inst.op
    if op in COMPONENTWISE_OPS:
        return _MASK_COMPONENTS[inst.dst.mask] if inst.dst is not None else ALL_LANES
    if op is _TEXKILL:
        return ALL_LANES
    return None


_TEXKILL = Op.TEXKILL  # (bound once: an enum member read off its class is an attribute call)


def read_components(inst: Inst, index: int) -> set[int]:
    """The components of source `index`'s register that `inst` reads."""
    src = inst.srcs[index]
    return {src.swz[lane] for lane in src_lanes(inst, index)}


def written(inst: Inst) -> tuple[int, ...]:
    return mask_components(inst.dst.mask) if inst.dst is not None else ()


def has_side_effect(inst: Inst) -> bool:
    """Instructions dead-code elimination must keep whatever they write."""
    if inst.op in FLOW_OPS or inst.op is _TEXKILL:
        return True
    return inst.dst is not None and not isinstance(inst.dst.reg, VReg)


def listing(code: list[Inst]) -> str:
    """The code as text, one instruction a line, flow control indented (for tests and debugging)."""
    lines = []
    depth = 0
    for inst in code:
        if inst.op in (Op.ENDIF, Op.ENDREP, Op.ENDLOOP, Op.ELSE):
            depth -= 1
        lines.append("  " * max(depth, 0) + repr(inst))
        if inst.op in (Op.IF, Op.IFC, Op.REP, Op.LOOP, Op.ELSE):
            depth += 1
    return "\n".join(lines)
