"""HLSL's types, as the type checker, the IR and every back end see them.

Types are immutable values: compare them with ``==``. Scalars, vectors and matrices are
"numeric"; their shape is (rows, cols) with scalars (1, 1), vectors (1, n) and matrices (r, c).
"""

from __future__ import annotations

import enum
import operator
from dataclasses import dataclass


class ScalarKind(enum.IntEnum):
    """Ordered by HLSL's promotion rank: a binary operator converts both sides to the higher."""

    BOOL = 0
    INT = 1
    UINT = 2
    HALF = 3
    FLOAT = 4
    DOUBLE = 5

    @property
    def is_float(self) -> bool:
        return self >= ScalarKind.HALF

    @property
    def is_integer(self) -> bool:
        return self in (ScalarKind.INT, ScalarKind.UINT)

    @property
    def hlsl_name(self) -> str:
        return self.name.lower()


class Type:
    """Base of all types."""

    def __str__(self) -> str:  # HLSL spelling, for diagnostics
        return self.hlsl_name

    @property
    def hlsl_name(self) -> str:
        raise NotImplementedError(type(self).__name__)  # every subclass defines it


@dataclass(frozen=True, slots=True)
class VoidType(Type):
    @property
    def hlsl_name(self) -> str:
        return "void"


@dataclass(frozen=True, slots=True)
class ScalarType(Type):
    kind: ScalarKind

    @property
    def hlsl_name(self) -> str:
        return self.kind.hlsl_name


@dataclass(frozen=True, slots=True)
class VectorType(Type):
    kind: ScalarKind
    size: int  # 1..4; HLSL's float1 is a one-component vector, distinct from float

    @property
    def hlsl_name(self) -> str:
        return f"{self.kind.hlsl_name}{self.size}"


@dataclass(frozen=True, slots=True)
class MatrixType(Type):
    kind: ScalarKind
    rows: int  # 1..4
    cols: int  # 1..4

    @property
    def hlsl_name(self) -> str:
        return f"{self.kind.hlsl_name}{self.rows}x{self.cols}"


@dataclass(frozen=True, slots=True)
class ArrayType(Type):
    element: Type
    length: int

    @property
    def hlsl_name(self) -> str:
        return f"{self.element.hlsl_name}[{self.length}]"


@dataclass(frozen=True, slots=True)
class StructField:
    name: str
    type: Type
    semantic: str | None = None


@dataclass(frozen=True, slots=True)
class StructType(Type):
    name: str
    fields: tuple[StructField, ...]

    @property
    def hlsl_name(self) -> str:
        return self.name

    def __hash__(self) -> int:
        # equal structs have equal names: the name alone, not the generated hash of every field's
        # name, type and semantic (a signature with a struct parameter is hashed at each call)
        return hash(self.name)

    def field(self, name: str) -> StructField | None:
        for f in self.fields:  # (a loop, no generator: asked at every member access)
            if f.name == name:
                return f
        return None


class SamplerDim(enum.Enum):
    GENERIC = "sampler"  # `sampler` / `SamplerState`: fxc lets tex2D read through it
    D1 = "sampler1D"
    D2 = "sampler2D"
    D3 = "sampler3D"
    CUBE = "samplerCUBE"


@dataclass(frozen=True, slots=True)
class SamplerType(Type):
    dim: SamplerDim

    @property
    def hlsl_name(self) -> str:
        return self.dim.value


@dataclass(frozen=True, slots=True)
class TextureType(Type):
    """`texture` objects: declared in effect files, bound to samplers by `sampler_state`; no value."""

    @property
    def hlsl_name(self) -> str:
        return "texture"


VOID = VoidType()
BOOL = ScalarType(ScalarKind.BOOL)
INT = ScalarType(ScalarKind.INT)
UINT = ScalarType(ScalarKind.UINT)
HALF = ScalarType(ScalarKind.HALF)
FLOAT = ScalarType(ScalarKind.FLOAT)
DOUBLE = ScalarType(ScalarKind.DOUBLE)
SAMPLER2D = SamplerType(SamplerDim.D2)
# one value per kind (the names above): building a frozen dataclass costs more than looking one
# up, and the checker asks for scalar types of a kind on every operator
SCALARS = {t.kind: t for t in (BOOL, INT, UINT, HALF, FLOAT, DOUBLE)}
# likewise for vectors, which every swizzle and constructor asks for, and matrices. One object per
# type also lets the checker's identity tests (`x.type is dst`) find a declared `float` and a
# literal's to be the same type without comparing them.
_VECTORS = {(kind, n): VectorType(kind, n) for kind in ScalarKind for n in range(1, 5)}
_MATRICES = {(kind, r, c): MatrixType(kind, r, c) for kind in ScalarKind for r in range(1, 5) for c in range(1, 5)}


def vector_type(kind: ScalarKind, size: int) -> VectorType:
    """`VectorType(kind, size)`, the shared value for sizes 1..4."""
    return _VECTORS.get((kind, size)) or VectorType(kind, size)


def matrix_type(kind: ScalarKind, rows: int, cols: int) -> MatrixType:
    """`MatrixType(kind, rows, cols)`, the shared value for sizes 1..4."""
    return _MATRICES.get((kind, rows, cols)) or MatrixType(kind, rows, cols)

NumericType = ScalarType | VectorType | MatrixType


# The numeric classes have no subclasses: a set lookup of the exact class is the checker's
# cheapest test, and it runs several times per operator of every expression
_NUMERIC_CLASSES = frozenset((ScalarType, VectorType, MatrixType))


# `t.type` of IR nodes and variables, as a C function: tuples of argument and parameter types are
# built per call and per function declaration without a comprehension's frame
type_of = operator.attrgetter("type")


def is_numeric(t: Type) -> bool:
    return type(t) in _NUMERIC_CLASSES


def scalar_kind(t: Type) -> ScalarKind:
    """The component kind of a numeric type."""
    assert isinstance(t, ScalarType | VectorType | MatrixType), t
    return t.kind


def shape(t: Type) -> tuple[int, int]:
    """(rows, cols): scalar (1, 1), vector n (1, n), matrix r x c (r, c)."""
    cls = type(t)
    if cls is ScalarType:
        return 1, 1
    if cls is VectorType:
        return 1, t.size
    if cls is MatrixType:
        return t.rows, t.cols
    raise TypeError(f"{t} has no shape")


def component_count(t: Type) -> int:
    """Number of scalar components; for arrays and structs, of all their leaves."""
    if isinstance(t, ArrayType):
        return t.length * component_count(t.element)
    if isinstance(t, StructType):
        return sum(component_count(f.type) for f in t.fields)
    rows, cols = shape(t)
    return rows * cols


def with_kind(t: Type, kind: ScalarKind) -> Type:
    """The same shape with another component kind (float3 -> bool3)."""
    if isinstance(t, ScalarType):
        return SCALARS[kind]
    if isinstance(t, VectorType):
        return _VECTORS.get((kind, t.size)) or VectorType(kind, t.size)
    if isinstance(t, MatrixType):
        return matrix_type(kind, t.rows, t.cols)
    raise TypeError(f"{t} is not numeric")


def vector_or_scalar(kind: ScalarKind, size: int) -> ScalarType | VectorType:
    """A scalar for size 1 (what a one-component swizzle gives), else a vector."""
    return SCALARS[kind] if size == 1 else _VECTORS.get((kind, size)) or VectorType(kind, size)


def from_shape(kind: ScalarKind, rows: int, cols: int, prefer_vector: bool = True) -> NumericType:
    """The numeric type of a shape: (1, 1) scalar, (1, n) vector (or 1xn matrix), else matrix."""
    if rows == 1 and cols == 1:
        return SCALARS[kind]
    if rows == 1 and prefer_vector:
        return vector_type(kind, cols)
    return matrix_type(kind, rows, cols)
