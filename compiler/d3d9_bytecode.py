"""The Direct3D 9 shader bytecode format: token layouts, opcodes, register types, the CTAB.

The one place that knows the byte format. The writer (`compiler/back/d3d9/`) and the reader
(`compiler/front/d3dbc/`) both take their tables and token helpers from here; nothing else in the
compiler needs them. The format is Microsoft's public "Direct3D shader codes" documentation (the
D3D9 driver DDK: version, instruction, destination/source parameter, comment and end tokens, and
D3DX's constant table comment).

A shader is a little-endian stream of 32-bit tokens:
  version token, then instructions and comments, then the end token 0x0000FFFF.
An instruction token holds the opcode (bits 0-15), opcode-specific controls (bits 16-23: the
comparison of `ifc`/`breakc`/`setp`, the `texld` variant), and, from shader model 2 on, the
number of tokens that follow it (bits 24-27); bit 28 marks a predicated instruction.
Parameter tokens (bit 31 set) name a register: its number (bits 0-10), its type split over bits
28-30 (low three bits) and 11-12 (high two), relative addressing (bit 13); a destination adds a
write mask (16-19) and result modifiers (20-23); a source a swizzle (16-23) and a modifier (24-27).
"""

from __future__ import annotations

import enum
import functools
import struct
from dataclasses import dataclass

# --------------------------------------------------------------------------- special tokens
END_TOKEN = 0x0000FFFF
COMMENT_OPCODE = 0xFFFE
PHASE_OPCODE = 0xFFFD
PIXEL_VERSION_PREFIX = 0xFFFF0000  # a pixel shader's version token: 0xFFFF0000 | major << 8 | minor
VERTEX_VERSION_PREFIX = 0xFFFE0000

PS_VERSIONS = {"ps_2_0": (2, 0), "ps_2_x": (2, 1), "ps_3_0": (3, 0)}


def version_token(profile: str) -> int:
    major, minor = PS_VERSIONS[profile]
    return PIXEL_VERSION_PREFIX | major << 8 | minor


def profile_of(token: int) -> str | None:
    """'ps_2_0', 'ps_2_x' or 'ps_3_0' for a pixel shader version token we read; else None.
    fxc writes ps_2_a and ps_2_b as version 2.1 (ps_2_x) too."""
    if token & 0xFFFF0000 != PIXEL_VERSION_PREFIX:
        return None
    version = ((token >> 8) & 0xFF, token & 0xFF)
    for name, v in PS_VERSIONS.items():
        if v == version:
            return name
    return None


def comment_token(length: int) -> int:
    """The token that starts a comment of `length` DWORDs (bits 16-30 hold the length)."""
    if not 0 <= length <= 0x7FFF:
        raise ValueError(f"comment of {length} DWORDs does not fit a comment token")
    return length << 16 | COMMENT_OPCODE


# --------------------------------------------------------------------------- opcodes
class Op(enum.IntEnum):
    NOP = 0
    MOV = 1
    ADD = 2
    SUB = 3
    MAD = 4
    MUL = 5
    RCP = 6
    RSQ = 7
    DP3 = 8
    DP4 = 9
    MIN = 10
    MAX = 11
    SLT = 12
    SGE = 13
    EXP = 14
    LOG = 15
    LIT = 16
    DST = 17
    LRP = 18
    FRC = 19
    M4x4 = 20
    M4x3 = 21
    M3x4 = 22
    M3x3 = 23
    M3x2 = 24
    CALL = 25
    CALLNZ = 26
    LOOP = 27
    RET = 28
    ENDLOOP = 29
    LABEL = 30
    DCL = 31
    POW = 32
    CRS = 33
    SGN = 34
    ABS = 35
    NRM = 36
    SINCOS = 37
    REP = 38
    ENDREP = 39
    IF = 40
    IFC = 41
    ELSE = 42
    ENDIF = 43
    BREAK = 44
    BREAKC = 45
    MOVA = 46
    DEFB = 47
    DEFI = 48
    TEXCOORD = 64
    TEXKILL = 65
    TEX = 66  # texld (texldp, texldb by the controls)
    TEXBEM = 67
    TEXBEML = 68
    TEXREG2AR = 69
    TEXREG2GB = 70
    TEXM3x2PAD = 71
    TEXM3x2TEX = 72
    TEXM3x3PAD = 73
    TEXM3x3TEX = 74
    TEXM3x3SPEC = 76
    TEXM3x3VSPEC = 77
    EXPP = 78
    LOGP = 79
    CND = 80
    DEF = 81
    TEXREG2RGB = 82
    TEXDP3TEX = 83
    TEXM3x2DEPTH = 84
    TEXDP3 = 85
    TEXM3x3 = 86
    TEXDEPTH = 87
    CMP = 88
    BEM = 89
    DP2ADD = 90
    DSX = 91
    DSY = 92
    TEXLDD = 93
    SETP = 94
    TEXLDL = 95
    BREAKP = 96


@dataclass(frozen=True)
class OpInfo:
    """What a pixel-shader opcode of shader model 2/3 takes and costs.

    `mnemonic` is fxc's listing name; `dst` is 1 when the instruction writes a register, `src` the
    number of source parameters; `texture` marks instructions that take texture slots (fxc's
    "texture" count), `flow` flow control, `slots` the instruction slots fxc counts for it.
    `profiles` lists the pixel profiles that have it.
    """

    mnemonic: str
    dst: int
    src: int
    slots: int = 1
    texture: bool = False
    flow: bool = False
    profiles: frozenset[str] = frozenset({"ps_2_0", "ps_2_x", "ps_3_0"})


_SM2X = frozenset({"ps_2_x", "ps_3_0"})
_SM3 = frozenset({"ps_3_0"})

OPS: dict[Op, OpInfo] = {
    Op.NOP: OpInfo("nop", 0, 0, slots=0),
    Op.MOV: OpInfo("mov", 1, 1),
    Op.ADD: OpInfo("add", 1, 2),
    Op.SUB: OpInfo("sub", 1, 2),
    Op.MAD: OpInfo("mad", 1, 3),
    Op.MUL: OpInfo("mul", 1, 2),
    Op.RCP: OpInfo("rcp", 1, 1),
    Op.RSQ: OpInfo("rsq", 1, 1),
    Op.DP3: OpInfo("dp3", 1, 2),
    Op.DP4: OpInfo("dp4", 1, 2),
    Op.MIN: OpInfo("min", 1, 2),
    Op.MAX: OpInfo("max", 1, 2),
    Op.EXP: OpInfo("exp", 1, 1),
    Op.LOG: OpInfo("log", 1, 1),
    Op.LRP: OpInfo("lrp", 1, 3, slots=2),
    Op.FRC: OpInfo("frc", 1, 1),
    Op.M4x4: OpInfo("m4x4", 1, 2, slots=4),
    Op.M4x3: OpInfo("m4x3", 1, 2, slots=3),
    Op.M3x4: OpInfo("m3x4", 1, 2, slots=4),
    Op.M3x3: OpInfo("m3x3", 1, 2, slots=3),
    Op.M3x2: OpInfo("m3x2", 1, 2, slots=2),
    Op.CALL: OpInfo("call", 0, 1, slots=2, flow=True, profiles=_SM2X),
    Op.CALLNZ: OpInfo("callnz", 0, 2, slots=3, flow=True, profiles=_SM2X),
    Op.LOOP: OpInfo("loop", 0, 2, slots=3, flow=True, profiles=_SM3),
    Op.RET: OpInfo("ret", 0, 0, flow=True, profiles=_SM2X),
    Op.ENDLOOP: OpInfo("endloop", 0, 0, slots=2, flow=True, profiles=_SM3),
    Op.LABEL: OpInfo("label", 0, 1, slots=0, flow=True, profiles=_SM2X),
    Op.DCL: OpInfo("dcl", 1, 0, slots=0),
    Op.POW: OpInfo("pow", 1, 2, slots=3),
    Op.CRS: OpInfo("crs", 1, 2, slots=2),
    Op.ABS: OpInfo("abs", 1, 1),
    Op.NRM: OpInfo("nrm", 1, 1, slots=3),
    Op.SINCOS: OpInfo("sincos", 1, 3, slots=8),  # ps_3_0 takes one source (src=1 there)
    Op.REP: OpInfo("rep", 0, 1, slots=3, flow=True, profiles=_SM2X),
    Op.ENDREP: OpInfo("endrep", 0, 0, slots=2, flow=True, profiles=_SM2X),
    Op.IF: OpInfo("if", 0, 1, slots=3, flow=True, profiles=_SM2X),
    Op.IFC: OpInfo("if", 0, 2, slots=3, flow=True, profiles=_SM2X),
    Op.ELSE: OpInfo("else", 0, 0, flow=True, profiles=_SM2X),
    Op.ENDIF: OpInfo("endif", 0, 0, flow=True, profiles=_SM2X),
    Op.BREAK: OpInfo("break", 0, 0, flow=True, profiles=_SM2X),
    Op.BREAKC: OpInfo("break", 0, 2, slots=3, flow=True, profiles=_SM2X),
    Op.DEFB: OpInfo("defb", 1, 0, slots=0, profiles=_SM2X),
    Op.DEFI: OpInfo("defi", 1, 0, slots=0, profiles=_SM2X),
    Op.TEXKILL: OpInfo("texkill", 0, 1, texture=True),  # the register is a destination-form token
    Op.TEX: OpInfo("texld", 1, 2, texture=True),
    Op.CMP: OpInfo("cmp", 1, 3),
    Op.DEF: OpInfo("def", 1, 0, slots=0),
    Op.DP2ADD: OpInfo("dp2add", 1, 3, slots=2),  # 2 slots: the ps_2_0 Instructions table
    Op.DSX: OpInfo("dsx", 1, 1, profiles=_SM2X),
    Op.DSY: OpInfo("dsy", 1, 1, profiles=_SM2X),
    Op.TEXLDD: OpInfo("texldd", 1, 4, slots=3, texture=True, profiles=_SM2X),
    Op.SETP: OpInfo("setp", 1, 2, profiles=_SM2X),
    Op.TEXLDL: OpInfo("texldl", 1, 2, slots=2, texture=True, profiles=_SM3),
    Op.BREAKP: OpInfo("breakp", 0, 1, slots=3, flow=True, profiles=_SM2X),
}

# sincos in ps_2_0/ps_2_x takes two constant registers holding these (D3DSINCOSCONST1 and 2, d3d9types.h)
SINCOS_CONST1 = (-1.5500992e-006, -2.1701389e-005, 0.0026041667, 0.00026041668)
SINCOS_CONST2 = (-0.020833334, -0.12500000, 1.0, 0.50000000)

# Controls (instruction token bits 16-23)
TEXLD_PROJECT = 1  # texldp
TEXLD_BIAS = 2  # texldb


class Comparison(enum.IntEnum):
    """`ifc`/`breakc`/`setp` comparison in the instruction token's controls."""

    GT = 1
    EQ = 2
    GE = 3
    LT = 4
    NE = 5
    LE = 6


INSTRUCTION_PREDICATED = 1 << 28


def instruction_token(op: Op | int, length: int, controls: int = 0, predicated: bool = False) -> int:
    """An instruction token; `length` is the number of tokens after it (shader model 2 and up)."""
    if not 0 <= length <= 15:
        raise ValueError(f"instruction of {length} parameter tokens does not fit the length field")
    return int(op) | (controls & 0xFF) << 16 | length << 24 | (INSTRUCTION_PREDICATED if predicated else 0)


@dataclass(slots=True, unsafe_hash=True)  # immutable; not frozen: see Parameter
class InstructionToken:
    op: int
    controls: int
    length: int
    predicated: bool


def decode_instruction(token: int) -> InstructionToken:
    return InstructionToken(token & 0xFFFF, (token >> 16) & 0xFF, (token >> 24) & 0xF,
                            bool(token & INSTRUCTION_PREDICATED))


# --------------------------------------------------------------------------- registers
class RegType(enum.IntEnum):
    TEMP = 0  # r#
    INPUT = 1  # v# (colour inputs in ps_2_0, every input in ps_3_0)
    CONST = 2  # c#
    TEXTURE = 3  # t# in pixel shaders (ADDR a0 in vertex shaders)
    RASTOUT = 4
    ATTROUT = 5
    OUTPUT = 6  # TEXCRDOUT
    CONSTINT = 7  # i#
    COLOROUT = 8  # oC#
    DEPTHOUT = 9  # oDepth
    SAMPLER = 10  # s#
    CONST2 = 11
    CONST3 = 12
    CONST4 = 13
    CONSTBOOL = 14  # b#
    LOOP = 15  # aL
    TEMPFLOAT16 = 16
    MISCTYPE = 17  # vPos (0), vFace (1)
    LABEL = 18
    PREDICATE = 19  # p0


MISC_VPOS = 0
MISC_VFACE = 1

# fxc's listing prefixes for pixel shaders
REGISTER_PREFIX = {
    RegType.TEMP: "r",
    RegType.INPUT: "v",
    RegType.CONST: "c",
    RegType.TEXTURE: "t",
    RegType.CONSTINT: "i",
    RegType.COLOROUT: "oC",
    RegType.SAMPLER: "s",
    RegType.CONSTBOOL: "b",
    RegType.LABEL: "l",
    RegType.PREDICATE: "p",
}


@functools.cache  # the validator names the operand of every check it makes
def register_name(kind: RegType | int, number: int) -> str:
    """fxc's name of a pixel-shader register: r0, c12, oC0, oDepth, vPos, vFace, aL, p0, ..."""
    if kind == RegType.DEPTHOUT:
        return "oDepth"
    if kind == RegType.LOOP:
        return "aL"
    if kind == RegType.MISCTYPE:
        return {MISC_VPOS: "vPos", MISC_VFACE: "vFace"}.get(number, f"misc{number}")
    prefix = REGISTER_PREFIX.get(kind)  # type: ignore[call-overload]  (an int finds its IntEnum key)
    return f"{prefix or f'reg{int(kind)}_'}{number}"


@dataclass(frozen=True)
class RegisterLimits:
    """How many registers of each type a pixel profile has (D3D9's caps for the profile)."""

    temp: int
    const: int
    texture: int  # t# (ps_2_0) -- ps_3_0 has none
    input: int  # v#
    sampler: int
    const_int: int
    const_bool: int
    color_out: int


REGISTER_LIMITS = {
    "ps_2_0": RegisterLimits(temp=12, const=32, texture=8, input=2, sampler=16, const_int=0, const_bool=0,
                             color_out=4),
    "ps_2_x": RegisterLimits(temp=32, const=32, texture=8, input=2, sampler=16, const_int=16, const_bool=16,
                             color_out=4),
    "ps_3_0": RegisterLimits(temp=32, const=224, texture=0, input=10, sampler=16, const_int=16, const_bool=16,
                             color_out=4),
}

# --------------------------------------------------------------------------- parameter tokens
PARAM_BIT = 1 << 31
RELATIVE_ADDRESSING = 1 << 13
WRITEMASK_ALL = 0xF


class ResultModifier(enum.IntFlag):
    NONE = 0
    SATURATE = 1
    PARTIAL_PRECISION = 2
    CENTROID = 4


class SourceModifier(enum.IntEnum):
    NONE = 0
    NEG = 1
    BIAS = 2
    BIASNEG = 3
    SIGN = 4
    SIGNNEG = 5
    COMP = 6
    X2 = 7
    X2NEG = 8
    DZ = 9
    DW = 10
    ABS = 11
    ABSNEG = 12
    NOT = 13


IDENTITY_SWIZZLE = (0, 1, 2, 3)


def _register_bits(kind: int, number: int) -> int:
    if not 0 <= number <= 0x7FF:
        raise ValueError(f"register number {number} does not fit a parameter token")
    return PARAM_BIT | (kind & 7) << 28 | (kind >> 3 & 3) << 11 | number


def destination_token(kind: RegType | int, number: int, mask: int = WRITEMASK_ALL,
                      modifiers: int = 0, relative: bool = False) -> int:
    """`mask` has bit 0 for x .. bit 3 for w."""
    return (_register_bits(int(kind), number) | (mask & 0xF) << 16 | (int(modifiers) & 0xF) << 20
            | (RELATIVE_ADDRESSING if relative else 0))


def source_token(kind: RegType | int, number: int, swizzle: tuple[int, int, int, int] = IDENTITY_SWIZZLE,
                 modifier: SourceModifier | int = SourceModifier.NONE, relative: bool = False) -> int:
    """`swizzle` is the component each of x, y, z, w reads (0..3)."""
    x, y, z, w = swizzle
    bits = ((x & 3) | (y & 3) << 2 | (z & 3) << 4 | (w & 3) << 6) << 16
    return (_register_bits(int(kind), number) | bits | (int(modifier) & 0xF) << 24
            | (RELATIVE_ADDRESSING if relative else 0))


@dataclass(slots=True, unsafe_hash=True)
class Parameter:
    """A decoded parameter token (destination or source: the fields of the other stay default).
    Immutable, but not a frozen dataclass: the validator decodes every parameter of every shader
    the back end writes, and a frozen dataclass's __init__ is several times slower."""

    kind: int
    number: int
    relative: bool
    mask: int = WRITEMASK_ALL
    modifiers: int = 0
    shift: int = 0
    swizzle: tuple[int, int, int, int] = IDENTITY_SWIZZLE
    modifier: int = 0


def register_kind(token: int) -> int:
    return (token >> 28) & 7 | ((token >> 11) & 3) << 3


def decode_destination(token: int) -> Parameter:
    return Parameter(register_kind(token), token & 0x7FF, bool(token & RELATIVE_ADDRESSING),
                     mask=(token >> 16) & 0xF, modifiers=(token >> 20) & 0xF, shift=(token >> 24) & 0xF)


# the swizzle of each value of a source token's 8 swizzle bits (decoded once, not per operand)
_SWIZZLES = tuple(tuple((bits >> (2 * i)) & 3 for i in range(4)) for bits in range(256))


def decode_source(token: int) -> Parameter:
    return Parameter(register_kind(token), token & 0x7FF, bool(token & RELATIVE_ADDRESSING),
                     swizzle=_SWIZZLES[(token >> 16) & 0xFF], modifier=(token >> 24) & 0xF)  # type: ignore[arg-type]


# --------------------------------------------------------------------------- declarations
class DeclUsage(enum.IntEnum):
    POSITION = 0
    BLENDWEIGHT = 1
    BLENDINDICES = 2
    NORMAL = 3
    PSIZE = 4
    TEXCOORD = 5
    TANGENT = 6
    BINORMAL = 7
    TESSFACTOR = 8
    POSITIONT = 9
    COLOR = 10
    FOG = 11
    DEPTH = 12
    SAMPLE = 13


class TextureType(enum.IntEnum):
    """A sampler declaration's texture type (dcl token bits 27-30)."""

    UNKNOWN = 0
    TEX_2D = 2
    CUBE = 3
    VOLUME = 4


TEXTURE_TYPE_SUFFIX = {TextureType.TEX_2D: "2d", TextureType.CUBE: "cube", TextureType.VOLUME: "volume"}


def usage_token(usage: DeclUsage | int, index: int = 0) -> int:
    """The token after `dcl` for an input register (ps_2_0 writes usage 0 for t#/v#)."""
    return PARAM_BIT | (int(usage) & 0x1F) | (index & 0xF) << 16


def sampler_decl_token(texture: TextureType | int) -> int:
    return PARAM_BIT | (int(texture) & 0xF) << 27


def decode_usage(token: int) -> tuple[int, int]:
    """(usage, index) of an input declaration's usage token."""
    return token & 0x1F, (token >> 16) & 0xF


def decode_sampler_texture(token: int) -> int:
    return (token >> 27) & 0xF


# --------------------------------------------------------------------------- floats
def float_token(value: float) -> int:
    return struct.unpack("<I", struct.pack("<f", value))[0]


def token_float(token: int) -> float:
    return struct.unpack("<f", struct.pack("<I", token & 0xFFFFFFFF))[0]


def pack_tokens(tokens: list[int]) -> bytes:
    return struct.pack(f"<{len(tokens)}I", *tokens)


def unpack_tokens(data: bytes) -> list[int]:
    """The whole DWORDs of `data` (a trailing partial DWORD is the reader's to report)."""
    count = len(data) // 4
    return list(struct.unpack(f"<{count}I", data[: count * 4]))


# --------------------------------------------------------------------------- the constant table
CTAB_FOURCC = 0x42415443  # 'CTAB' as a little-endian DWORD
CTAB_HEADER_SIZE = 28  # D3DXSHADER_CONSTANTTABLE
CTAB_CONSTANT_INFO_SIZE = 20  # D3DXSHADER_CONSTANTINFO
CTAB_TYPE_INFO_SIZE = 16  # D3DXSHADER_TYPEINFO
CTAB_MEMBER_INFO_SIZE = 8  # D3DXSHADER_STRUCTMEMBERINFO


class RegisterSet(enum.IntEnum):
    """D3DXREGISTER_SET: which register file a constant lives in."""

    BOOL = 0
    INT4 = 1
    FLOAT4 = 2
    SAMPLER = 3


class ParameterClass(enum.IntEnum):
    """D3DXPARAMETER_CLASS"""

    SCALAR = 0
    VECTOR = 1
    MATRIX_ROWS = 2
    MATRIX_COLUMNS = 3
    OBJECT = 4
    STRUCT = 5


class ParameterType(enum.IntEnum):
    """D3DXPARAMETER_TYPE"""

    VOID = 0
    BOOL = 1
    INT = 2
    FLOAT = 3
    STRING = 4
    TEXTURE = 5
    TEXTURE1D = 6
    TEXTURE2D = 7
    TEXTURE3D = 8
    TEXTURECUBE = 9
    SAMPLER = 10
    SAMPLER1D = 11
    SAMPLER2D = 12
    SAMPLER3D = 13
    SAMPLERCUBE = 14


# HLSL's spelling of the object types, as fxc's listing header writes them
PARAMETER_TYPE_NAMES = {
    ParameterType.BOOL: "bool",
    ParameterType.INT: "int",
    ParameterType.FLOAT: "float",
    ParameterType.SAMPLER: "sampler",
    ParameterType.SAMPLER1D: "sampler1D",
    ParameterType.SAMPLER2D: "sampler2D",
    ParameterType.SAMPLER3D: "sampler3D",
    ParameterType.SAMPLERCUBE: "samplerCUBE",
    ParameterType.TEXTURE: "texture",
}


@dataclass(frozen=True)
class CtabMember:
    """D3DXSHADER_STRUCTMEMBERINFO: one field of a struct constant."""

    name: str
    type: CtabType


@dataclass(frozen=True)
class CtabType:
    """D3DXSHADER_TYPEINFO: a constant's HLSL type (`elements` > 1 for an array of it)."""

    cls: int  # ParameterClass
    type: int  # ParameterType
    rows: int = 1
    columns: int = 1
    elements: int = 1
    members: tuple[CtabMember, ...] = ()


@dataclass(frozen=True)
class CtabConstant:
    """D3DXSHADER_CONSTANTINFO: a named constant and the registers it occupies.

    `default` is its default value as D3DX stores it (float32s, four a register), or None."""

    name: str
    register_set: int  # RegisterSet
    register_index: int
    register_count: int
    type: CtabType
    default: tuple[float, ...] | None = None


@dataclass(frozen=True)
class ConstantTable:
    """The D3DXSHADER_CONSTANTTABLE comment: names and types of the shader's constants."""

    constants: tuple[CtabConstant, ...] = ()
    creator: str = ""
    target: str = ""  # the profile, e.g. 'ps_2_0'
    version: int = 0  # the version token of the shader it describes
    flags: int = 0


def encode_constant_table(table: ConstantTable) -> list[int]:
    """The DWORDs of a CTAB comment's payload, 'CTAB' first, in fxc's layout: the header, the
    constant infos, then per constant its name, type info (struct members after it) and default
    value, then the target and creator strings; strings are NUL-terminated and the table is
    padded to whole DWORDs with 0xAB, as fxc pads it. Offsets count from the header's start."""
    out = bytearray(CTAB_HEADER_SIZE + CTAB_CONSTANT_INFO_SIZE * len(table.constants))

    def string(text: str, align: bool = True) -> int:
        at = len(out)
        out.extend(text.encode("utf-8") + b"\0")
        if align:
            pad()
        return at

    def pad() -> None:
        out.extend(b"\xab" * (-len(out) % 4))

    def type_info(t: CtabType) -> int:
        at = len(out)
        out.extend(bytes(CTAB_TYPE_INFO_SIZE))
        members_at = 0
        if t.members:
            members_at = len(out)
            out.extend(bytes(CTAB_MEMBER_INFO_SIZE * len(t.members)))
            for i, m in enumerate(t.members):
                name_at = string(m.name)
                struct.pack_into("<2I", out, members_at + CTAB_MEMBER_INFO_SIZE * i, name_at, type_info(m.type))
        struct.pack_into("<6HI", out, at, t.cls, t.type, t.rows, t.columns, t.elements, len(t.members), members_at)
        return at

    for i, c in enumerate(table.constants):
        name_at = string(c.name)
        type_at = type_info(c.type)
        default_at = 0
        if c.default is not None:
            default_at = len(out)
            out.extend(struct.pack(f"<{len(c.default)}f", *c.default))
        struct.pack_into("<I4H2I", out, CTAB_HEADER_SIZE + CTAB_CONSTANT_INFO_SIZE * i, name_at, c.register_set,
                         c.register_index, c.register_count, 0, type_at, default_at)
    target_at = string(table.target, align=False)
    creator_at = string(table.creator, align=False)
    pad()
    struct.pack_into("<7I", out, 0, CTAB_HEADER_SIZE, creator_at, table.version, len(table.constants),
                     CTAB_HEADER_SIZE, table.flags, target_at)
    return [CTAB_FOURCC, *unpack_tokens(bytes(out))]
