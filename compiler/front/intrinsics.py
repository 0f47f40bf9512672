"""HLSL's intrinsic functions for pixel shaders, as a data table of signature patterns.

Each signature is a list of parameter patterns and a result pattern, resolved against the
argument types like fxc's own intrinsic tables:

- ``T`` any numeric (scalar, vector or matrix), ``V`` scalar or vector, ``M`` matrix, ``Q`` square
  matrix, ``S`` scalar: all generic parameters of one call share one component kind (the
  highest argument kind) and ``T``/``V``/``M``/``Q`` share one shape (scalars splat, longer
  vectors truncate, as binary operators do).
- ``f`` ``f2`` ``f3`` ``f4``: fixed float types; ``s1`` ``s2`` ``s3`` ``sC``: samplers of that
  dimension (a generic `sampler` fits all).
- results: a parameter pattern, ``void``, ``bT``/``iT`` (bool/int of T's shape), ``tM`` (the
  transposed matrix), ``i4``, ``S``.
- ``kinds``: ``float`` (int and bool arguments become float, as fxc does for sin(int)),
  ``numeric`` (ints stay ints; bool becomes int), ``any`` (bool stays bool).
`mul` has its own rule (`match_mul`) because its result shape depends on both operands.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..types import (
    FLOAT,
    SCALARS,
    VOID,
    MatrixType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    Type,
    VectorType,
    from_shape,
    is_numeric,
    matrix_type,
    shape,
    vector_type,
    with_kind,
)
from .convert import common_type, conversion_cost, is_scalar_like


@dataclass(frozen=True, slots=True)
class Intrinsic:
    name: str
    params: tuple[str, ...]
    result: str
    kinds: str = "float"
    out_args: tuple[int, ...] = ()
    min_profile: int = 2  # 3: ps_3_0 only (or ps_2_a/ps_2_b for derivatives)
    generic: tuple[int, ...] = ()  # positions of T/V/M/Q/S parameters (derived, for speed)
    shaped: tuple[int, ...] = ()  # positions of T/V/M/Q parameters


@dataclass(frozen=True, slots=True)
class Match:
    intrinsic: Intrinsic
    param_types: tuple[Type, ...]
    result: Type
    cost: int


def _sig(spec: str, kinds: str = "float", out: tuple[int, ...] = (), ps: int = 2) -> list[tuple]:
    """'a b c: name1 name2 -> R' written compactly: `_sig('T T -> T: atan2 pow')`."""
    params, rest = spec.split("->")
    result, names = rest.split(":")
    return [(n, tuple(params.split()), result.strip(), kinds, out, ps) for n in names.split()]


_TABLE_SPECS = [
    *_sig("T -> T: abs", "numeric"),
    *_sig("T -> T: acos asin atan ceil cos cosh degrees exp exp2 floor frac log log10 log2 radians "
          "round rsqrt saturate sin sinh sqrt tan tanh trunc"),
    *_sig("T T -> T: atan2 fmod pow step ldexp"),
    *_sig("T T -> T: max min", "numeric"),
    *_sig("T T T -> T: clamp", "numeric"),
    *_sig("T T T -> T: lerp smoothstep"),
    *_sig("T -> b: all any", "any"),
    *_sig("T -> bT: isfinite isinf isnan"),
    *_sig("T -> iT: sign", "numeric"),
    *_sig("T -> void: clip"),
    *_sig("T T T -> void: sincos", out=(1, 2)),
    *_sig("T T -> T: modf frexp", out=(1,)),
    *_sig("V V -> S: dot", "numeric"),
    *_sig("V -> S: length"),
    *_sig("V V -> S: distance"),
    *_sig("V -> V: normalize"),
    *_sig("V V -> V: reflect"),
    *_sig("V V S -> V: refract"),
    *_sig("V V V -> V: faceforward"),
    *_sig("f3 f3 -> f3: cross"),
    *_sig("f f f -> f4: lit"),
    *_sig("f4 -> i4: D3DCOLORtoUBYTE4"),
    *_sig("Q -> S: determinant"),
    *_sig("M -> tM: transpose", "any"),
    *_sig("T -> T: ddx ddy fwidth", ps=3),
    *_sig("s1 f -> f4: tex1D"),
    *_sig("s1 f f f -> f4: tex1D tex1Dgrad", ps=3),
    *_sig("s1 f4 -> f4: tex1Dbias tex1Dproj"),
    *_sig("s1 f4 -> f4: tex1Dlod", ps=3),
    *_sig("s2 f2 -> f4: tex2D"),
    *_sig("s2 f2 f2 f2 -> f4: tex2D tex2Dgrad", ps=3),
    *_sig("s2 f4 -> f4: tex2Dbias tex2Dproj"),
    *_sig("s2 f4 -> f4: tex2Dlod", ps=3),
    *_sig("s3 f3 -> f4: tex3D"),
    *_sig("s3 f3 f3 f3 -> f4: tex3D tex3Dgrad", ps=3),
    *_sig("s3 f4 -> f4: tex3Dbias tex3Dproj"),
    *_sig("s3 f4 -> f4: tex3Dlod", ps=3),
    *_sig("sC f3 -> f4: texCUBE"),
    *_sig("sC f3 f3 f3 -> f4: texCUBE texCUBEgrad", ps=3),
    *_sig("sC f4 -> f4: texCUBEbias texCUBEproj"),
    *_sig("sC f4 -> f4: texCUBElod", ps=3),
]


_GENERIC = frozenset("TVMQS")


def _build() -> dict[str, tuple[Intrinsic, ...]]:
    table: dict[str, list[Intrinsic]] = {}
    for name, params, result, kinds, out, ps in _TABLE_SPECS:
        generic = tuple(i for i, p in enumerate(params) if p in _GENERIC)
        shaped = tuple(i for i, p in enumerate(params) if p in "TVMQ")
        table.setdefault(name, []).append(Intrinsic(name, params, result, kinds, out, ps, generic, shaped))
    table["mul"] = [Intrinsic("mul", ("A", "B"), "mul", "numeric")]
    return {k: tuple(v) for k, v in table.items()}


INTRINSICS: dict[str, tuple[Intrinsic, ...]] = _build()

# Intrinsics HLSL has but a WPF pixel shader cannot use: the reason is the error message.
UNAVAILABLE: dict[str, str] = {
    **{n: f"'{n}' reinterprets bits, which needs shader model 4; ps_2_0 and ps_3_0 cannot"
       for n in ("asfloat", "asint", "asuint", "asdouble", "f16tof32", "f32tof16", "countbits",
                 "firstbithigh", "firstbitlow", "reversebits")},
    "noise": "'noise' is only available to texture shaders, not to pixel shaders",
    "tex4D": "'tex4D' does not exist in Direct3D 9 pixel shaders",
    "tex4Dbias": "'tex4Dbias' does not exist in Direct3D 9 pixel shaders",
    "tex4Dgrad": "'tex4Dgrad' does not exist in Direct3D 9 pixel shaders",
    "tex4Dlod": "'tex4Dlod' does not exist in Direct3D 9 pixel shaders",
    "tex4Dproj": "'tex4Dproj' does not exist in Direct3D 9 pixel shaders",
}

_FIXED: dict[str, Type] = {
    "f": FLOAT,
    "f2": vector_type(ScalarKind.FLOAT, 2),
    "f3": vector_type(ScalarKind.FLOAT, 3),
    "f4": vector_type(ScalarKind.FLOAT, 4),
    "i4": vector_type(ScalarKind.INT, 4),
}
_SAMPLERS = {"s1": SamplerDim.D1, "s2": SamplerDim.D2, "s3": SamplerDim.D3, "sC": SamplerDim.CUBE}


def match(intr: Intrinsic, args: list[Type]) -> Match | None:
    """The overload `intr` instantiated for these argument types, or None if it does not fit."""
    if len(args) != len(intr.params):
        return None
    if intr.name == "mul":
        return match_mul(intr, args)
    generic = [args[i] for i in intr.generic]
    if any(not is_numeric(a) for a in generic):
        return None
    g: Type | None = None
    kind = ScalarKind.FLOAT
    if generic:
        kind = max(a.kind for a in generic)
        if intr.kinds == "float" and not kind.is_float:
            kind = ScalarKind.FLOAT
        elif intr.kinds == "numeric" and kind is ScalarKind.BOOL:
            kind = ScalarKind.INT
        shaped = [args[i] for i in intr.shaped]
        g = common_type(shaped) if shaped else SCALARS[kind]
        if g is None:
            return None
        g = with_kind(g, kind)
        pats = set(intr.params)
        if ("V" in pats and isinstance(g, MatrixType)) or (pats & {"M", "Q"} and not isinstance(g, MatrixType)):
            return None
        if "Q" in pats and g.rows != g.cols:
            return None
    params: list[Type] = []
    cost = 0
    for i, (a, p) in enumerate(zip(args, intr.params, strict=True)):
        if p in _SAMPLERS:
            if not isinstance(a, SamplerType) or a.dim not in (_SAMPLERS[p], SamplerDim.GENERIC):
                return None
            params.append(a)
            continue
        t = SCALARS[kind] if p == "S" else (g if p in _GENERIC else _FIXED[p])
        assert t is not None
        c = conversion_cost(a, t)
        if c is None or (i in intr.out_args and c != 0):
            return None
        cost += c
        params.append(t)
    return Match(intr, tuple(params), _result(intr.result, g, kind), cost)


def _result(pattern: str, g: Type | None, kind: ScalarKind) -> Type:
    if pattern == "void":
        return VOID
    if pattern in _FIXED:
        return _FIXED[pattern]
    if pattern == "S":
        return SCALARS[kind]
    if pattern == "b":
        return SCALARS[ScalarKind.BOOL]
    assert g is not None
    if pattern == "bT":
        return with_kind(g, ScalarKind.BOOL)
    if pattern == "iT":
        return with_kind(g, ScalarKind.INT)
    if pattern == "tM":
        assert isinstance(g, MatrixType)
        return matrix_type(g.kind, g.cols, g.rows)
    return g


def match_mul(intr: Intrinsic, args: list[Type]) -> Match | None:
    """mul(a, b): scalar scales anything; vector·vector is a dot product; a vector on the left
    is a row vector, on the right a column vector; the inner sizes must agree, the larger
    side truncating (with fxc's warning) to the smaller."""
    a, b = args
    if not (is_numeric(a) and is_numeric(b)):
        return None
    kind = max(a.kind, b.kind)
    if kind is ScalarKind.BOOL:
        kind = ScalarKind.INT
    if is_scalar_like(a) or is_scalar_like(b):
        other = b if is_scalar_like(a) else a
        t = with_kind(other, kind)
        s = SCALARS[kind]
        pa, pb = (s, t) if is_scalar_like(a) else (t, s)
        if is_scalar_like(a) and is_scalar_like(b):
            pa = pb = t = s
        return _mul_match(intr, args, (pa, pb), t)
    (ar, ac), (br, bc) = shape(a), shape(b)
    a_vec, b_vec = isinstance(a, VectorType), isinstance(b, VectorType)
    if a_vec and b_vec:
        n = min(ac, bc)
        v = vector_type(kind, n)
        return _mul_match(intr, args, (v, v), SCALARS[kind])
    if a_vec:  # row vector times matrix
        n = min(ac, br)
        return _mul_match(intr, args, (vector_type(kind, n), matrix_type(kind, n, bc)),
                          from_shape(kind, 1, bc))
    if b_vec:  # matrix times column vector
        n = min(ac, bc)
        return _mul_match(intr, args, (matrix_type(kind, ar, n), vector_type(kind, n)),
                          from_shape(kind, 1, ar))
    n = min(ac, br)
    return _mul_match(intr, args, (matrix_type(kind, ar, n), matrix_type(kind, n, bc)),
                      from_shape(kind, ar, bc, prefer_vector=False))


def _mul_match(intr: Intrinsic, args: list[Type], params: tuple[Type, Type], result: Type) -> Match | None:
    cost = 0
    for a, p in zip(args, params, strict=True):
        c = conversion_cost(a, p)
        if c is None:
            return None
        cost += c
    return Match(intr, params, result, cost)
