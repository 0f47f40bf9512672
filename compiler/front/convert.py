"""HLSL's conversions between types: what is allowed implicitly or by a cast, and at what cost.

The checker calls `convert` wherever a value meets a type (assignment, argument, return,
initialiser, cast); it returns the value wrapped in an explicit `ir.Convert`, or None when
HLSL forbids it. `conversion_cost` ranks candidate overloads the way fxc does: exact match
first, then a kind change, then a splat, then a truncation.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import ir
from ..diagnostics import Diagnostics
from ..source import Span
from ..types import (
    SCALARS,
    ArrayType,
    MatrixType,
    NumericType,
    ScalarKind,
    ScalarType,
    StructType,
    Type,
    VectorType,
    component_count,
    from_shape,
    is_numeric,
    shape,
    vector_or_scalar,
    vector_type,
    with_kind,
)


@dataclass(frozen=True, slots=True)
class ErrorType(Type):
    """The type of an expression that already produced an error: it silences follow-up errors."""

    @property
    def hlsl_name(self) -> str:
        return "<error>"


ERROR = ErrorType()


def is_error(t: Type) -> bool:
    return type(t) is ErrorType


def error_expr(span: Span | None) -> ir.Expr:
    return ir.Const(ERROR, span, ())


def is_scalar_like(t: Type) -> bool:
    """Scalars, one-component vectors and 1x1 matrices: these splat to any shape."""
    cls = type(t)
    if cls is ScalarType:
        return True
    if cls is VectorType:
        return t.size == 1
    return cls is MatrixType and t.rows == 1 and t.cols == 1


def _mode(src: Type, dst: Type, explicit: bool) -> ir.ConvertMode | None:
    """How a numeric `src` becomes numeric `dst` (ignoring kinds), or None if it cannot."""
    sr, sc = shape(src)
    dr, dc = shape(dst)
    if (sr, sc) == (dr, dc):
        if type(src) is type(dst):
            return ir.ConvertMode.KIND
        return ir.ConvertMode.RESHAPE  # float1 <-> float, float1x3 <-> float3
    if sr * sc == 1:
        return ir.ConvertMode.SPLAT
    s_mat, d_mat = isinstance(src, MatrixType), isinstance(dst, MatrixType)
    if isinstance(dst, ScalarType):
        return ir.ConvertMode.TRUNCATE
    if not s_mat and not d_mat:  # vector -> smaller vector
        return ir.ConvertMode.TRUNCATE if dc < sc else None
    if s_mat and d_mat:
        if dr <= sr and dc <= sc:
            return ir.ConvertMode.TRUNCATE
        return ir.ConvertMode.RESHAPE if explicit and dr * dc == sr * sc else None
    # vector <-> matrix: same component count reshapes (float4 <-> float2x2)
    if sr * sc == dr * dc:
        return ir.ConvertMode.RESHAPE
    if explicit and dr * dc < sr * sc and isinstance(dst, VectorType):
        return ir.ConvertMode.TRUNCATE  # (float2)m: the leading components
    return None


def conversion_cost(src: Type, dst: Type) -> int | None:
    """Implicit conversion cost for overload resolution: 0 exact ... None impossible."""
    if src == dst:
        return 0
    if is_error(src) or is_error(dst):
        return 0
    if not (is_numeric(src) and is_numeric(dst)):
        return None
    mode = _mode(src, dst, explicit=False)
    if mode is None:
        return None
    kind_cost = 0 if src.kind == dst.kind else (1 if _promotes(src.kind, dst.kind) else 2)
    shape_cost = {ir.ConvertMode.KIND: 0, ir.ConvertMode.RESHAPE: 1, ir.ConvertMode.SPLAT: 3,
                  ir.ConvertMode.TRUNCATE: 6}[mode]
    return kind_cost + shape_cost


def _promotes(a: ScalarKind, b: ScalarKind) -> bool:
    return b > a


def convert(
    expr: ir.Expr, dst: Type, diags: Diagnostics, span: Span | None = None, *, explicit: bool = False
) -> ir.Expr | None:
    """`expr` as a value of `dst`, or None if HLSL does not allow it (the caller reports).

    Implicit truncation warns X3206 at `span` (the expression by default), as fxc does.
    """
    src = expr.type
    if src is dst:
        return expr
    if type(src) is ScalarType and type(dst) is ScalarType:
        # scalar to scalar, what most conversions in long code are (`x * 0.5 + 1`'s int): equal, or
        # a change of kind, without the general path's tests (`_mode` gives KIND for these)
        if src.kind is dst.kind:
            return expr
        if type(expr) is ir.Const:  # a literal's value converted here (`_const_values` for one component)
            values = expr.value
            kind = dst.kind
            return ir.Const(dst, expr.span, (cast_scalar(values[0], kind),) if len(values) == 1
                            else tuple(cast_scalar(v, kind) for v in values))
        return ir.Convert(dst, expr.span, expr, _KIND, explicit)
    if src == dst or type(src) is ErrorType or type(dst) is ErrorType:
        return expr
    span = span or expr.span
    if is_numeric(src) and is_numeric(dst):
        mode = _mode(src, dst, explicit)
        if mode is None:
            return None
        if mode is ir.ConvertMode.TRUNCATE and not explicit:
            diags.warning("X3206", "implicit truncation of vector type", span)
        if isinstance(expr, ir.Const) and mode in (ir.ConvertMode.KIND, ir.ConvertMode.SPLAT,
                                                   ir.ConvertMode.RESHAPE):
            return ir.Const(dst, expr.span, _const_values(expr.value, src, dst, mode))
        return ir.Convert(dst, expr.span, expr, mode, explicit)
    if explicit and is_scalar_like(src) and isinstance(dst, (StructType, ArrayType)):
        return _zero_cast(expr, dst, diags)
    if explicit and is_numeric(src) and isinstance(dst, ArrayType):
        return _vector_to_array(expr, src, dst, diags)
    if isinstance(src, StructType) and isinstance(dst, StructType):
        return _struct_cast(expr, src, dst, diags, explicit)
    return None


def _struct_cast(expr: ir.Expr, src: StructType, dst: StructType, diags: Diagnostics,
                 explicit: bool) -> ir.Expr | None:
    """A struct as another struct type, member by member, as legacy HLSL converts them (even
    implicitly: `VS_OUTPUT VS(VS_INPUT input) { return input; }` compiles with fxc) when the
    target has no more members than the source and each converts. Only a value that reading
    twice cannot change (a variable or a member of one) is taken apart; else None (X3017)."""
    base = expr
    while isinstance(base, ir.Member):
        base = base.base
    if not isinstance(base, ir.VarRef) or len(dst.fields) > len(src.fields):
        return None
    args = []
    for have, want in zip(src.fields, dst.fields, strict=False):
        part = convert(ir.Member(have.type, expr.span, expr, have.name), want.type, diags, explicit=explicit)
        if part is None:
            return None
        args.append(part)
    return ir.Construct(dst, expr.span, args)


def components_of(x: ir.Expr, start: int, count: int) -> ir.Expr:
    """`count` components of a numeric value from `start` on, in row-major order: a swizzle, or
    matrix elements."""
    t = x.type
    kind = t.kind
    if isinstance(t, MatrixType):
        els = tuple(divmod(i, t.cols) for i in range(start, start + count))
        return ir.MatrixElements(vector_or_scalar(kind, count), x.span, x, els)
    return ir.Swizzle(vector_or_scalar(kind, count), x.span, x, tuple(range(start, start + count)))


def _vector_to_array(expr: ir.Expr, src: NumericType, dst: ArrayType, diags: Diagnostics) -> ir.Expr | None:
    """`(int[4])input.BlendIndices`: a vector's (or matrix's) components, in order, as the elements
    of an array of as many scalars or vectors (fxc accepts the cast; the DirectX SDK's skinning
    shaders use it). As for struct casts, only a value that reading twice cannot change is taken
    apart; else None (X3017)."""
    base = expr
    while isinstance(base, (ir.Member, ir.Swizzle)):
        base = base.base
    element = dst.element
    if not isinstance(base, ir.VarRef) or not isinstance(element, (ScalarType, VectorType)):
        return None
    per = component_count(element)
    if per * dst.length != component_count(src):
        return None
    elements = []
    for i in range(dst.length):
        converted = convert(components_of(expr, i * per, per), element, diags, explicit=True)
        if converted is None:
            return None
        elements.append(converted)
    return ir.Construct(dst, expr.span, elements)


def _const_values(values: tuple, src: Type, dst: Type, mode: ir.ConvertMode) -> tuple:
    kind = dst.kind
    vals = (cast_scalar(values[0], kind),) if len(values) == 1 else tuple(cast_scalar(v, kind) for v in values)
    if mode is ir.ConvertMode.SPLAT:
        return vals[:1] * component_count(dst)
    return vals


_HALF, _BOOL = ScalarKind.HALF, ScalarKind.BOOL  # module names: an enum class lookup costs a call
_KIND = ir.ConvertMode.KIND


def cast_scalar(v: bool | int | float, kind: ScalarKind) -> bool | int | float:
    """One component converted to `kind` the way HLSL does (float -> int truncates toward zero)."""
    if kind >= _HALF:  # half, float, double: the usual case, first
        return float(v)
    if kind is _BOOL:
        return bool(v)
    # int and uint
    if isinstance(v, float):
        if v != v or v in (float("inf"), float("-inf")):
            return 0
        v = int(v)
    v = int(v) & 0xFFFFFFFF
    return v - (1 << 32) if kind is ScalarKind.INT and v >= 1 << 31 else v


def _zero_cast(expr: ir.Expr, dst: Type, diags: Diagnostics) -> ir.Expr | None:
    """`(MyStruct)0`: the scalar converted to every leaf of the aggregate."""
    if isinstance(dst, ArrayType):
        elem = convert(expr, dst.element, diags, explicit=True)
        return None if elem is None else ir.Construct(dst, expr.span, [elem] * dst.length)
    if isinstance(dst, StructType):
        args = []
        for f in dst.fields:
            a = convert(expr, f.type, diags, explicit=True)
            if a is None:
                return None
            args.append(a)
        return ir.Construct(dst, expr.span, args)
    return convert(expr, dst, diags, explicit=True)


def common_type(types: list[Type]) -> Type | None:
    """The type both (all) operands of a component-wise operator become, or None on mismatch.

    Kind: the highest rank. Shape: scalar-likes splat; vectors truncate to the shortest,
    matrices to the smallest rows and columns; a vector never meets a matrix (unless one of
    them has one component, or their shapes are 1xN and N).
    """
    if len(types) == 2 and type(types[0]) is ScalarType and type(types[1]) is ScalarType:
        # the usual operands of an operator (`x * 0.5`, `i + 1`): the higher rank, no search
        return types[0] if types[0].kind >= types[1].kind else types[1]
    kind = max(t.kind for t in types)
    shaped = [t for t in types if not is_scalar_like(t)]
    if not shaped:
        first = types[0]
        if all(type(t) is type(first) for t in types):
            return with_kind(first, kind)
        return SCALARS[kind]
    vecs = [t for t in shaped if isinstance(t, VectorType)]
    mats = [t for t in shaped if isinstance(t, MatrixType)]
    if vecs and mats:
        # float4 with float1x4 or float4x1 behaves as vectors
        if all(m.rows == 1 or m.cols == 1 for m in mats):
            n = min([v.size for v in vecs] + [m.rows * m.cols for m in mats])
            return vector_type(kind, n)
        return None
    if vecs:
        return vector_type(kind, min(v.size for v in vecs))
    return from_shape(kind, min(m.rows for m in mats), min(m.cols for m in mats), prefer_vector=False)


def to_bool_shape(t: Type) -> Type:
    return with_kind(t, ScalarKind.BOOL)
