"""The constant table (CTAB comment) of a shader: the uniforms the code reads, by name, with their
registers and types, as fxc writes it (tools and D3DX read parameter names and registers from it).

A uniform appears when the code reads one of its registers; its register count ends at the last
register read (fxc trims an array or matrix the same way). Matrices are column-major (register k
holds column k), as the checker lays them out.
"""

from __future__ import annotations

import functools

from ... import d3d9_bytecode as bc
from ... import ir
from ...front.check import register_count
from ...types import (
    ArrayType,
    MatrixType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    Type,
    VectorType,
)
from .asm import File, Fixed, Inst

NO_PRESHADER = 0x100  # D3DXSHADER_NO_PRESHADER, the flags of every fxc pixel shader table seen
_SETS = {"c": bc.RegisterSet.FLOAT4, "i": bc.RegisterSet.INT4, "b": bc.RegisterSet.BOOL, "s": bc.RegisterSet.SAMPLER}
_FILES = {"c": File.CONST, "i": File.CONSTINT, "b": File.CONSTBOOL, "s": File.SAMPLER}
_SAMPLERS = {SamplerDim.GENERIC: bc.ParameterType.SAMPLER, SamplerDim.D1: bc.ParameterType.SAMPLER1D,
             SamplerDim.D2: bc.ParameterType.SAMPLER2D, SamplerDim.D3: bc.ParameterType.SAMPLER3D,
             SamplerDim.CUBE: bc.ParameterType.SAMPLERCUBE}


# Remembered: a pure function of the (frozen, hashable) type, asked for every uniform a shader
# reads; the answer is frozen dataclasses, several to a type, each a slow frozen __init__, and
# the library's uniforms are a few dozen distinct types.
@functools.lru_cache(maxsize=1024)
def ctab_type(t: Type) -> bc.CtabType:
    """D3DX's type description of an HLSL type."""
    if isinstance(t, ArrayType):
        inner = ctab_type(t.element)
        return bc.CtabType(inner.cls, inner.type, inner.rows, inner.columns, inner.elements * t.length, inner.members)
    if isinstance(t, StructType):
        members = tuple(bc.CtabMember(f.name, ctab_type(f.type)) for f in t.fields)
        columns = sum(m.type.rows * m.type.columns * m.type.elements for m in members)
        return bc.CtabType(bc.ParameterClass.STRUCT, bc.ParameterType.VOID, 1, columns, 1, members)
    if isinstance(t, SamplerType):
        return bc.CtabType(bc.ParameterClass.OBJECT, _SAMPLERS[t.dim])
    kind = t.kind  # type: ignore[attr-defined]
    ptype = bc.ParameterType.BOOL if kind is ScalarKind.BOOL else (
        bc.ParameterType.INT if kind.is_integer else bc.ParameterType.FLOAT)
    if isinstance(t, ScalarType):
        return bc.CtabType(bc.ParameterClass.SCALAR, ptype)
    if isinstance(t, VectorType):
        return bc.CtabType(bc.ParameterClass.VECTOR, ptype, 1, t.size)
    assert isinstance(t, MatrixType)
    return bc.CtabType(bc.ParameterClass.MATRIX_COLUMNS, ptype, t.rows, t.cols)


def read_registers(code: list[Inst]) -> set[tuple[File, int]]:
    return {(s.reg.file, s.reg.number) for inst in code for s in inst.srcs if isinstance(s.reg, Fixed)}


def constant_table(module: ir.Module, profile: str, code: list[Inst], creator: str,
                   defined: set[int] | frozenset[int] = frozenset(),
                   read: set[tuple[File, int]] | None = None) -> list[int]:
    """The CTAB comment's tokens (comment token first), constants sorted by name as fxc sorts them,
    flagged D3DXSHADER_NO_PRESHADER as fxc flags a pixel shader without a preshader. `defined`:
    the float registers the shader's `def`s fill (reading one reads a literal, not a uniform);
    `read`: `read_registers(code)` where the caller has it."""
    read = (read_registers(code) if read is None else read) - {(File.CONST, number) for number in defined}
    constants = []
    for var in module.uniforms:
        reg = var.register
        if reg is None or reg.kind not in _SETS:
            continue
        count = register_count(var.type, reg.kind) if reg.kind != "s" else _length(var.type)
        used = [k for k in range(count) if (_FILES[reg.kind], reg.index + k) in read]
        if not used:
            continue
        constants.append(bc.CtabConstant(var.name, _SETS[reg.kind], reg.index, max(used) + 1, ctab_type(var.type)))
    constants.sort(key=lambda c: c.name.encode("utf-8"))
    table = bc.ConstantTable(tuple(constants), creator, profile, bc.version_token(profile), NO_PRESHADER)
    payload = bc.encode_constant_table(table)
    return [bc.comment_token(len(payload)), *payload]


def _length(t: Type) -> int:
    n = 1
    while isinstance(t, ArrayType):
        n *= t.length
        t = t.element
    return n
