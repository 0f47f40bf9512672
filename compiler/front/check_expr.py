"""Expressions: AST to typed IR, with HLSL's conversions made explicit.

Every function returns an `ir.Expr`. An expression that failed gets the ERROR type after
exactly one diagnostic; anything built on an ERROR operand stays ERROR silently, so one
mistake gives one message.
"""

from __future__ import annotations

import functools
import math
import re

from .. import consteval, ir
from ..ir_walk import LVALUE_PARTS, has_effects
from ..types import (
    SCALARS,
    ArrayType,
    MatrixType,
    SamplerDim,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    TextureType,
    Type,
    VectorType,
    component_count,
    is_numeric,
    type_of,
    vector_or_scalar,
    with_kind,
)
from . import ast
from .convert import (
    ERROR,
    ErrorType,
    cast_scalar,
    common_type,
    components_of,
    conversion_cost,
    convert,
    error_expr,
    is_error,
    is_scalar_like,
)
from .dynamic import note_assignment
from .intrinsics import INTRINSICS, UNAVAILABLE, Match, match
from .scope import Ctx, FunctionInfo
from .typenames import resolve, with_dims

E_NOT_IN_PROFILE = "X4532"  # fxc: cannot map expression to pixel shader instruction set

_ARITH = frozenset("+-*/%")
_COMPARE = frozenset(("<", ">", "<=", ">=", "==", "!="))
_BITS = frozenset(("&", "|", "^", "<<", ">>"))
_LOGIC = frozenset(("&&", "||"))
_NO_USERS: list[FunctionInfo] = []  # a name no user function has (read, never changed)
_NUMBER_OPS = _ARITH | _COMPARE  # the operators of binary_op's fast path
_BOOL = SCALARS[ScalarKind.BOOL]
_BOOL_KIND = ScalarKind.BOOL
_INT = SCALARS[ScalarKind.INT]
_UINT = SCALARS[ScalarKind.UINT]
# isinstance tests' classes as tuples built once (a union written in the call is built at each call)
_SELECTIONS = (ir.Swizzle, ir.MatrixElements)
_ELEMENTS = (ir.Index, ir.Member)
_CONVERTED = (ir.Convert, ir.Const, ir.Construct)
_SIMPLE_ARGS = (ir.VarRef, ir.Const, *LVALUE_PARTS)
_LITERAL_KINDS = {"": ScalarKind.FLOAT, "f": ScalarKind.FLOAT, "h": ScalarKind.HALF, "l": ScalarKind.DOUBLE}
# a literal's type by its suffix, looked up once per literal (no kind, then type, lookup)
_LITERAL_TYPES = {suffix: SCALARS[kind] for suffix, kind in _LITERAL_KINDS.items()}
_FLOAT_TYPE = SCALARS[ScalarKind.FLOAT]
# Enum members as module names: `ir.VarKind.UNIFORM` is a lookup on the enum class that costs a
# call (about 80 ns in Python 3.11), and these are asked at every name and assignment.
_UNIFORM = ir.VarKind.UNIFORM
_CONST_GLOBAL = ir.VarKind.CONST_GLOBAL
_IN = ir.Direction.IN


def check_expr(ctx: Ctx, e: ast.Expr) -> ir.Expr:
    return _DISPATCH[type(e)](ctx, e)


def _not_an_expression(ctx: Ctx, e: ast.Expr) -> ir.Expr:
    ctx.diags.error("X3000", "syntax error: this expression is not allowed here", e.span)
    return error_expr(e.span)


class _Dispatch(dict):
    """Class of AST expression -> its checker; a class without one is X3000 (`__missing__`), so
    the operators below call the table directly: a frame of `check_expr` less per operand of
    long generated expressions, with no test for the missing case."""

    def __missing__(self, key: type) -> object:
        return _not_an_expression


def const_int(ctx: Ctx, e: ast.Expr) -> int | None:
    """A compile-time integer (array sizes, template arguments, case labels), else None."""
    x = check_expr(ctx, e)
    if is_error(x.type) or not is_scalar_like(x.type):
        return None
    value = consteval.fold(x)
    if value is None or len(value) != 1:
        return None
    v = value[0]
    if isinstance(v, float):  # `a[1e999]` folds to inf (int() of it raises), NaN is no size either
        return int(v) if math.isfinite(v) and v == int(v) else None
    return int(v)


def coerce(ctx: Ctx, x: ir.Expr, dst: Type) -> ir.Expr:
    """Implicit conversion of `x` to `dst`; X3017 if HLSL refuses it."""
    if x.type is dst:
        return x  # what convert gives, without the call: most values already have their type
    out = convert(x, dst, ctx.diags)
    if out is None:
        ctx.diags.error("X3017", f"cannot implicitly convert from '{x.type}' to '{dst}'", x.span)
        return error_expr(x.span)
    return out


def resolve_type(ctx: Ctx, tn: ast.TypeName, dims: list[ast.Expr | None] | None = None,
                 unsized: int | None = None) -> Type:
    t = resolve(ctx, tn, const_int)
    return with_dims(ctx, t, dims, const_int, unsized, tn.span) if dims else t


# --------------------------------------------------------------------------- leaves
def _int(ctx: Ctx, e: ast.IntLiteral) -> ir.Expr:
    value = e.value
    type_ = _UINT if "u" in e.suffix or value > 0x7FFFFFFF else _INT  # as C: 0xFFFFFFFF is unsigned
    if value > 0xFFFFFFFF:
        shown = str(value) if value < 1 << 64 else "of more than 64 bits"
        ctx.diags.warning("SZ0202", f"integer literal {shown} does not fit in 32 bits; it is truncated", e.span)
        value &= 0xFFFFFFFF
    return ir.Const(type_, e.span, (value,))


def _float(ctx: Ctx, e: ast.FloatLiteral) -> ir.Expr:
    return ir.Const(_LITERAL_TYPES.get(e.suffix, _FLOAT_TYPE), e.span, (float(e.value),))


def _bool(ctx: Ctx, e: ast.BoolLiteral) -> ir.Expr:
    return ir.Const(_BOOL, e.span, (bool(e.value),))


def _name(ctx: Ctx, e: ast.Name) -> ir.Expr:
    var = ctx.names.get(e.name)  # `ctx.lookup`, without its frame: asked of every name read
    if var is None:
        if e.name in ("true", "false"):
            return ir.Const(SCALARS[ScalarKind.BOOL], e.span, (e.name == "true",))
        if e.name in ctx.functions or e.name in INTRINSICS:
            ctx.diags.error("X3000", f"'{e.name}' is a function: call it with (...)", e.span)
        else:
            ctx.diags.error("X3004", f"undeclared identifier '{e.name}'", e.span)
        return error_expr(e.span)
    t = var.type
    if type(t) is ErrorType:
        return error_expr(e.span)
    if var.kind is _UNIFORM:
        ctx.uniform_read = True  # compiler.front.dynamic asks
    return ir.VarRef(t, e.span, var)


# --------------------------------------------------------------------------- operators
def _binary(ctx: Ctx, e: ast.Binary) -> ir.Expr:
    table = _DISPATCH
    node: ast.Expr = e.left
    if type(node) is not ast.Binary:  # one operator (most): no spine to gather
        return binary_op(ctx, e.op, table[type(node)](ctx, node), table[type(e.right)](ctx, e.right), e)
    # `a + b + c + ...` nests to the left: walk that spine in a loop, not by recursion, so that
    # long sums (unrolled filters, generated code) do not hit Python's recursion limit
    spine = [e]
    while type(node) is ast.Binary:  # (ast.Binary has no subclasses)
        spine.append(node)
        node = node.left
    left = table[type(node)](ctx, node)
    for b in reversed(spine):
        right = b.right
        left = binary_op(ctx, b.op, left, table[type(right)](ctx, right), b)
    return left


def binary_op(ctx: Ctx, op: str, left: ir.Expr, right: ir.Expr, e: ast.Expr) -> ir.Expr:
    lt, rt = left.type, right.type
    if (type(lt) is ScalarType and type(rt) is ScalarType and op in _NUMBER_OPS
            and (lk := lt.kind) is not _BOOL_KIND and (rk := rt.kind) is not _BOOL_KIND):
        # scalar arithmetic and comparisons of numbers (not bools), most of what long generated
        # code does: the higher rank, the other side converted (convert, not coerce: one scalar
        # kind always converts to another), none of the general path's tests. Operands of one
        # kind need no conversion (convert would give them back: a declared `float` and a literal's
        # are equal types, not always one object)
        if lk is rk:
            return ir.Binary(_BOOL if op in _COMPARE else lt, e.span, op, left, right)
        ct = lt if lk > rk else rt
        a = left if lt is ct else convert(left, ct, ctx.diags)
        b = right if rt is ct else convert(right, ct, ctx.diags)
        return ir.Binary(_BOOL if op in _COMPARE else ct, e.span, op, a, b)
    if is_error(left.type) or is_error(right.type):
        return error_expr(e.span)
    if not (is_numeric(left.type) and is_numeric(right.type)):
        return _not_numeric(ctx, op, left, right, e)
    # the same type on both sides is its own common type (most operators in real code): no search
    ct = left.type if left.type == right.type else common_type([left.type, right.type])
    if ct is None:
        ctx.diags.error("X3020", "type mismatch", e.span,
                        (f"'{left.type}' {op} '{right.type}': a vector meets a matrix", e.span))
        return error_expr(e.span)
    if op in _LOGIC:
        ct = with_kind(ct, ScalarKind.BOOL)
    elif op in _BITS:
        if ct.kind.is_float:
            ctx.diags.error("X3082", "int or unsigned int type required", e.span)
            return error_expr(e.span)
        if ct.kind is ScalarKind.BOOL:
            ct = with_kind(ct, ScalarKind.INT)
    elif op in _ARITH and ct.kind is ScalarKind.BOOL:
        ct = with_kind(ct, ScalarKind.INT)
    a = left if left.type == ct else coerce(ctx, left, ct)
    b = right if right.type == ct else coerce(ctx, right, ct)
    result = with_kind(ct, ScalarKind.BOOL) if op in _COMPARE else ct
    return ir.Binary(result, e.span, op, a, b)


def _not_numeric(ctx: Ctx, op: str, left: ir.Expr, right: ir.Expr, e: ast.Expr) -> ir.Expr:
    side = left if not is_numeric(left.type) else right
    # fxc's choice of message depends on the operator
    if op in ("==", "!="):
        ctx.diags.error("X3020", "type mismatch", e.span, (f"'{side.type}' cannot be compared", side.span))
    elif op in _BITS:
        ctx.diags.error("X3082", "int or unsigned int type required", side.span)
    else:
        ctx.diags.error("X3022", "scalar, vector, or matrix expected", side.span,
                        (f"this operand is a '{side.type}'", side.span))
    return error_expr(e.span)


def _unary(ctx: Ctx, e: ast.Unary) -> ir.Expr:
    x = check_expr(ctx, e.operand)
    if is_error(x.type):
        return error_expr(e.span)
    if not is_numeric(x.type):
        ctx.diags.error("X3022", "scalar, vector, or matrix expected", x.span, (f"this operand is a '{x.type}'", x.span))
        return error_expr(e.span)
    if e.op in ("++", "--"):
        if not require_lvalue(ctx, x):
            return error_expr(e.span)
        one = ir.Const(x.type, e.span, (_one(x.type.kind),) * component_count(x.type))
        step = ir.Binary(x.type, e.span, e.op[0], x, one)
        return ir.Assign(x.type, e.span, x, step, yields_old=e.postfix)
    if e.op == "!":
        t = with_kind(x.type, ScalarKind.BOOL)
        return ir.Unary(t, e.span, "!", coerce(ctx, x, t))
    if e.op == "~" and x.type.kind.is_float:
        ctx.diags.error("X3082", "int or unsigned int type required", e.span)
        return error_expr(e.span)
    t = with_kind(x.type, ScalarKind.INT) if x.type.kind is ScalarKind.BOOL else x.type
    return ir.Unary(t, e.span, e.op, coerce(ctx, x, t))


def _one(kind: ScalarKind) -> int | float:
    return 1.0 if kind.is_float else 1


def _assign(ctx: Ctx, e: ast.Assign) -> ir.Expr:
    table = _DISPATCH  # (as `_binary` calls it)
    target = table[type(e.target)](ctx, e.target)
    value = table[type(e.value)](ctx, e.value)
    t = target.type
    if type(t) is ErrorType or type(value.type) is ErrorType:
        return error_expr(e.span)
    op = e.op
    if type(target) is ir.Construct and op == "=" and _assignable_parts(target, value):
        return _assign_parts(ctx, target, value, e)
    if not require_lvalue(ctx, target):
        return error_expr(e.span)
    if op != "=":
        value = binary_op(ctx, op[:-1], target, value, e)
        if type(value.type) is ErrorType:
            return error_expr(e.span)
    if (value.type is not t and not is_numeric(t) and t != value.type
            and not (isinstance(t, StructType) and isinstance(value.type, StructType))):
        # (a struct meets a struct: coerce decides)
        ctx.diags.error("X3017", f"cannot convert from '{value.type}' to '{t}'", value.span)
        return error_expr(e.span)
    note_assignment(ctx, target, value)
    return ir.Assign(t, e.span, target, value if value.type is t else coerce(ctx, value, t))


def _assignable_parts(target: ir.Construct, value: ir.Expr) -> bool:
    """`float4(dxSize, dx) = ddx(...)` (the DirectX SDK's parallax occlusion mapping, which fxc
    builds): a numeric constructor of l-values as a target, each taking its run of the value's
    components. Only for a value without effects, which may then be read once per part."""
    return (is_numeric(target.type) and is_numeric(value.type) and not has_effects(value)
            and all(is_numeric(a.type) and lvalue_problem(a) is None for a in target.args))


def _assign_parts(ctx: Ctx, target: ir.Construct, value: ir.Expr, e: ast.Assign) -> ir.Expr:
    whole = coerce(ctx, value, target.type)
    if is_error(whole.type):
        return error_expr(e.span)
    writes: list[ir.Expr] = []
    at = 0
    for part in target.args:
        n = component_count(part.type)
        piece = components_of(whole, at, n)
        writes.append(ir.Assign(part.type, e.span, part, coerce(ctx, piece, part.type)))
        note_assignment(ctx, part, piece)
        at += n
    return ir.Sequence(target.type, e.span, [*writes, target])  # its value: the parts, written


def _conditional(ctx: Ctx, e: ast.Conditional) -> ir.Expr:
    cond = check_expr(ctx, e.condition)
    a = check_expr(ctx, e.if_true)
    b = check_expr(ctx, e.if_false)
    if is_error(cond.type) or is_error(a.type) or is_error(b.type):
        return error_expr(e.span)
    if not is_numeric(cond.type):
        ctx.diags.error("X3020", "conditional must be numeric", cond.span)
        return error_expr(e.span)
    if not (is_numeric(a.type) and is_numeric(b.type)):
        if a.type != b.type:
            ctx.diags.error("X3020", "type mismatch", e.span, (f"the branches are '{a.type}' and '{b.type}'", e.span))
            return error_expr(e.span)
        return ir.Select(a.type, e.span, coerce(ctx, cond, SCALARS[ScalarKind.BOOL]), a, b)
    ct = common_type([a.type, b.type])
    if ct is None:
        ctx.diags.error("X3020", "type mismatch", e.span, (f"the branches are '{a.type}' and '{b.type}'", e.span))
        return error_expr(e.span)
    if not is_scalar_like(cond.type):
        # fxc: a vector condition fixes the result's shape; the branches splat to it but never
        # widen (X3017), and a narrower condition than the branches is an error of its own
        if not is_scalar_like(ct) and component_count(ct) > component_count(cond.type):
            ctx.diags.error("X3020", "dimension of conditional does not match value", cond.span)
            return error_expr(e.span)
        ct = with_kind(cond.type, ct.kind)
    cond_t = SCALARS[ScalarKind.BOOL] if is_scalar_like(cond.type) else with_kind(ct, ScalarKind.BOOL)
    return ir.Select(ct, e.span, coerce(ctx, cond, cond_t), coerce(ctx, a, ct), coerce(ctx, b, ct))


def _comma(ctx: Ctx, e: ast.Comma) -> ir.Expr:
    xs = [check_expr(ctx, x) for x in e.exprs]
    if any(is_error(x.type) for x in xs):
        return error_expr(e.span)
    return ir.Sequence(xs[-1].type, e.span, xs)


# --------------------------------------------------------------------------- l-values
def lvalue_problem(x: ir.Expr) -> tuple[str, str] | None:
    """Why `x` cannot be assigned to (fxc's code and message), or None if it can."""
    if type(x) is ir.VarRef:
        v = x.var
        kind = v.kind
        if kind is _UNIFORM and not v.is_const:
            return "X3025", "global variables are implicitly constant, enable compatibility mode to allow modification"
        if v.is_const or kind is _CONST_GLOBAL:
            return "X3025", "l-value specifies const object"
        if type(v.type) is SamplerType:
            return "X3025", "l-value specifies const object"
        return None
    if isinstance(x, _SELECTIONS):
        items = x.components if isinstance(x, ir.Swizzle) else x.elements
        if len(set(items)) != len(items):
            return "X3025", _REPEATED
        return lvalue_problem(x.base)
    if isinstance(x, _ELEMENTS):
        return lvalue_problem(x.base)
    return "X3025", "l-value specifies const object"


# fxc reports a swizzle that repeats a component as a const object; the note says why.
_REPEATED = "l-value specifies const object"
_REPEATED_NOTE = "a component appears twice in this swizzle, so it cannot be assigned to"


def require_lvalue(ctx: Ctx, x: ir.Expr) -> bool:
    problem = lvalue_problem(x)
    if problem is not None:
        ctx.diags.error(problem[0], problem[1], x.span, *_why(x))
        return False
    return True


def _why(x: ir.Expr) -> list[tuple[str, object]]:
    while isinstance(x, LVALUE_PARTS):
        items = x.components if isinstance(x, ir.Swizzle) else getattr(x, "elements", None)
        if items is not None and len(set(items)) != len(items):
            return [(_REPEATED_NOTE, x.span)]
        x = x.base
    return []


# --------------------------------------------------------------------------- members, swizzles, indexing
_SWIZZLE_SETS = ("xyzw", "rgba")
_MATRIX_ELEMENT = re.compile(r"_m([0-3])([0-3])|_([1-4])([1-4])")


def _member(ctx: Ctx, e: ast.Member) -> ir.Expr:
    base = _DISPATCH[type(e.base)](ctx, e.base)
    t = base.type
    cls = type(t)  # (the type classes have no subclasses)
    if cls is ScalarType or cls is VectorType:  # a swizzle, the commonest member, tested first
        comps = _swizzle(e.name, 1 if cls is ScalarType else t.size)
        if comps is not None:
            return ir.Swizzle(vector_or_scalar(t.kind, len(comps)), e.span, base, comps)
    elif cls is ErrorType:
        return error_expr(e.span)
    elif cls is StructType:
        f = t.field(e.name)
        if f is not None:
            return ir.Member(f.type, e.span, base, e.name)
    elif cls is MatrixType:
        elements = _matrix_elements(e.name, t)
        if elements is not None:
            return ir.MatrixElements(vector_or_scalar(t.kind, len(elements)), e.span, base, elements)
    ctx.diags.error("X3018", f"invalid subscript '{e.name}'", e.name_span)
    return error_expr(e.span)


@functools.lru_cache(maxsize=512)  # a handful of names, asked once per member expression
def _swizzle(name: str, size: int) -> tuple[int, ...] | None:
    if not 1 <= len(name) <= 4:
        return None
    for letters in _SWIZZLE_SETS:
        if all(c in letters for c in name):
            comps = tuple(letters.index(c) for c in name)
            return comps if max(comps) < size else None
    return None


def _matrix_elements(name: str, t: MatrixType) -> tuple[tuple[int, int], ...] | None:
    out: list[tuple[int, int]] = []
    pos = 0
    zero_based: bool | None = None
    while pos < len(name):
        m = _MATRIX_ELEMENT.match(name, pos)
        if m is None:
            return None
        zb = m.group(1) is not None
        if zero_based is not None and zb != zero_based:
            return None  # fxc does not mix _m00 and _11 in one swizzle
        zero_based = zb
        r, c = (int(m.group(1)), int(m.group(2))) if zb else (int(m.group(3)) - 1, int(m.group(4)) - 1)
        if r >= t.rows or c >= t.cols:
            return None
        out.append((r, c))
        pos = m.end()
    return tuple(out) if 1 <= len(out) <= 4 else None


def _index(ctx: Ctx, e: ast.Index) -> ir.Expr:
    base = check_expr(ctx, e.base)
    index = check_expr(ctx, e.index)
    if is_error(base.type) or is_error(index.type):
        return error_expr(e.span)
    t = base.type
    if isinstance(t, ArrayType):
        elem, length = t.element, t.length
    elif isinstance(t, VectorType):
        elem, length = SCALARS[t.kind], t.size
    elif isinstance(t, MatrixType):
        elem, length = vector_or_scalar(t.kind, t.cols), t.rows
    else:
        ctx.diags.error("X3121", "array, matrix, vector, or indexable object type expected in index expression",
                        e.base.span)
        return error_expr(e.span)
    if not is_scalar_like(index.type):
        ctx.diags.error("X3120", "invalid type for index - index must be a scalar, or a vector with the correct "
                        "number of dimensions", index.span)
        return error_expr(e.span)
    index = coerce(ctx, index, SCALARS[ScalarKind.INT] if index.type.kind is not ScalarKind.UINT
                   else SCALARS[ScalarKind.UINT])
    value = consteval.fold(index)
    if value is not None and not 0 <= int(value[0]) < length:
        ctx.diags.error("X3504", "array index out of bounds", index.span)
        return error_expr(e.span)
    return ir.Index(elem, e.span, base, index)


# --------------------------------------------------------------------------- constructors and casts
def _construct(ctx: Ctx, e: ast.Construct) -> ir.Expr:
    t = resolve_type(ctx, e.type)
    args = [check_expr(ctx, a) for a in e.args]
    if is_error(t) or any(is_error(a.type) for a in args):
        return error_expr(e.span)
    if not is_numeric(t):
        ctx.diags.error("X3037", "constructors only defined for numeric base types", e.span)
        return error_expr(e.span)
    return numeric_constructor(ctx, t, args, e.span)


def numeric_constructor(ctx: Ctx, t: Type, args: list[ir.Expr], span: object) -> ir.Expr:
    for a in args:
        if not is_numeric(a.type):
            ctx.diags.error("X3017", f"cannot convert from '{a.type}' to '{t}'", a.span)
            return error_expr(span)
    need = component_count(t)
    have = sum(component_count(a.type) for a in args)
    if len(args) == 1 and (have == 1 or have >= need):
        out = convert(args[0], t, ctx.diags, explicit=True)  # float4(x) splats; float3x3(m4) is a cast
        if out is not None:
            return out
    if have != need:
        ctx.diags.error("X3014", "incorrect number of arguments to numeric-type constructor", span)
        return error_expr(span)
    return ir.Construct(t, span, [kind_only(a, t.kind) for a in args])


def kind_only(x: ir.Expr, kind: ScalarKind) -> ir.Expr:
    """`x` with its components converted to `kind`, shape unchanged (constructor arguments)."""
    if x.type.kind is kind:
        return x
    t = with_kind(x.type, kind)
    if isinstance(x, ir.Const):
        return ir.Const(t, x.span, tuple(cast_scalar(v, kind) for v in x.value))
    return ir.Convert(t, x.span, x, ir.ConvertMode.KIND, explicit=True)


def _cast(ctx: Ctx, e: ast.Cast) -> ir.Expr:
    t = resolve_type(ctx, e.type, e.array_dims)
    x = check_expr(ctx, e.operand)
    if is_error(t) or is_error(x.type):
        return error_expr(e.span)
    out = convert(x, t, ctx.diags, explicit=True)
    if out is None:
        ctx.diags.error("X3017", f"cannot convert from '{x.type}' to '{t}'", e.span)
        return error_expr(e.span)
    if out is x:
        return x
    if isinstance(out, _CONVERTED):
        out.span = e.span
    return out


# --------------------------------------------------------------------------- calls
@functools.lru_cache(maxsize=4096)
def _best_intrinsic(name: str, types: tuple[Type, ...]) -> Match | None:
    """The cheapest overload of intrinsic `name` for these argument types, the first of equals: a
    pure function of them, so asked once per distinct call, not once per call (`max` has dozens of
    overloads; fifty thousand calls of it took seconds)."""
    found = [m for i in INTRINSICS.get(name, ()) if (m := match(i, list(types))) is not None]
    return min(found, key=lambda m: m.cost, default=None)


def _call(ctx: Ctx, e: ast.Call) -> ir.Expr:
    args = [check_expr(ctx, a) for a in e.args]
    types = tuple(map(type_of, args))
    if ErrorType in map(type, types):  # is_error of each, in C
        return error_expr(e.span)
    users = ctx.functions.get(e.callee, _NO_USERS)
    intrinsics = INTRINSICS.get(e.callee, ())
    if not users and not intrinsics:
        if e.callee in UNAVAILABLE:
            ctx.diags.error("SZ0201", UNAVAILABLE[e.callee], e.callee_span)
        elif e.callee in ctx.types:
            ctx.diags.error("X3037", "constructors only defined for numeric base types", e.span)
        elif ctx.lookup(e.callee) is not None:
            ctx.diags.error("X3000", f"'{e.callee}' is a variable, not a function", e.callee_span)
        else:
            ctx.diags.error("X3004", f"undeclared identifier '{e.callee}'", e.callee_span)
        return error_expr(e.span)
    user_costs: list[tuple[int, FunctionInfo]] = []
    best_user = None
    if users:  # (most calls are of intrinsics: none of this for them)
        exact = None if e.callee in ctx.loose else ctx.signatures.get((e.callee, types))
        if exact is not None:
            # Cost 0 needs equal types, and no other overload has this signature: the one best match,
            # ahead of any intrinsic, found without costing every overload.
            return _user_call(ctx, exact, args, e)
        user_costs = [(c, f) for f in users if (c := _user_cost(f, args)) is not None]
        best_user = min((c for c, _ in user_costs), default=None)
    best_intr = _best_intrinsic(e.callee, types) if intrinsics else None
    if best_user is not None and (best_intr is None or best_user <= best_intr.cost):
        tied = [f for c, f in user_costs if c == best_user]
        if len(tied) > 1:
            ctx.diags.error("X3067", f"'{e.callee}': ambiguous function call", e.callee_span)
            return error_expr(e.span)
        return _user_call(ctx, tied[0], args, e)
    if best_intr is not None:
        return _intrinsic_call(ctx, best_intr, args, e)
    what = "function" if users else "intrinsic function"
    ctx.diags.error("X3013", f"'{e.callee}': no matching {len(args)} parameter {what}", e.callee_span,
                    *_candidates(users, intrinsics))
    return error_expr(e.span)


def _candidates(users: list[FunctionInfo], intrinsics: tuple) -> list[tuple[str, object]]:
    notes: list[tuple[str, object]] = []
    for f in users:
        fn = f.function
        params = ", ".join(f"{p.direction.value + ' ' if p.direction is not ir.Direction.IN else ''}{p.type}"
                           for p in fn.params)
        notes.append((f"candidate: {fn.return_type} {fn.name}({params})", fn.span))
    if intrinsics:
        shown = sorted({f"{i.name}({', '.join(i.params)})" for i in intrinsics})
        notes.append(("possible intrinsic forms: " + "; ".join(shown), None))
    return notes


def _user_cost(f: FunctionInfo, args: list[ir.Expr]) -> int | None:
    params = f.function.params
    required = sum(1 for d in f.defaults if d is None)
    if not required <= len(args) <= len(params):
        return None
    cost = 0
    for a, p in zip(args, params, strict=False):
        c = conversion_cost(a.type, p.type)
        if c is None:
            return None
        if p.direction is not _IN and c != 0:
            return None
        cost += c
    return cost


def _user_call(ctx: Ctx, f: FunctionInfo, args: list[ir.Expr], e: ast.Call) -> ir.Expr:
    fn = f.function
    out: list[ir.Expr] = []
    for i, p in enumerate(fn.params):
        if i < len(args) and p.direction is not _IN:
            if not _require_out_arg(ctx, args[i]):
                return error_expr(e.span)
            out.append(args[i])
        elif i < len(args):
            out.append(coerce(ctx, args[i], p.type))
        else:
            default = f.defaults[i]
            assert default is not None
            out.append(default)
    (ctx.current.calls if ctx.current is not None else ctx.global_calls).append(f)
    call = ir.Call(fn.return_type, e.span, fn, out)
    for a, p in zip(args, fn.params, strict=False):
        if p.direction is not _IN:
            note_assignment(ctx, a, call)
    return call


_TEXTURE_METHODS = {"Sample": "tex2D"}  # what fxc maps onto D3D9's texld in ps_2_0/ps_3_0


def _method(ctx: Ctx, e: ast.MethodCall) -> ir.Expr:
    """`tex.Sample(s, uv)` on a global texture object: fxc's legacy mode samples through a
    sampler bound to the texture's register number (t0 -> s0), as tex2D does."""
    base = check_expr(ctx, e.base)
    args = [check_expr(ctx, a) for a in e.args]
    if is_error(base.type) or any(is_error(a.type) for a in args):
        return error_expr(e.span)
    if not (isinstance(base, ir.VarRef) and isinstance(base.type, TextureType) and base.var.kind is ir.VarKind.UNIFORM):
        ctx.diags.error("X3018", f"invalid subscript '{e.name}'", e.name_span)
        return error_expr(e.span)
    function = _TEXTURE_METHODS.get(e.name)
    if function is None or len(args) != 2 or not isinstance(args[0].type, SamplerType):
        ctx.diags.error("SZ0201", f"'{e.name}' on a texture object needs shader model 4 (ps_2_0 and ps_3_0 "
                        "have Sample(sampler, uv); write tex2D otherwise)", e.name_span)
        return error_expr(e.span)
    sampler = _texture_sampler(ctx, base.var)
    if isinstance(args[0], ir.VarRef) and args[0].var.kind is ir.VarKind.UNIFORM:
        ctx.sample_states[id(args[0].var)] = args[0].var
    ref = ir.VarRef(sampler.type, args[0].span, sampler)
    call = ast.Call(e.span, function, e.name_span, [])
    best = min((m for i in INTRINSICS[function] if (m := match(i, [ref.type, args[1].type])) is not None),
               key=lambda m: m.cost, default=None)
    if best is None:
        ctx.diags.error("X3013", f"'{e.name}': no matching 2 parameter intrinsic method", e.name_span)
        return error_expr(e.span)
    return _intrinsic_call(ctx, best, [ref, args[1]], call)


def _texture_sampler(ctx: Ctx, texture: ir.Variable) -> ir.Variable:
    found = ctx.texture_samplers.get(id(texture))
    if found is None:
        index = ctx.texture_registers.get(id(texture))
        found = ir.Variable(texture.name, SamplerType(SamplerDim.D2), ir.VarKind.UNIFORM, texture.span,
                            register=None if index is None else ir.Register("s", index),
                            register_explicit=index is not None)
        ctx.texture_samplers[id(texture)] = found
    return found


def _intrinsic_call(ctx: Ctx, m: Match, args: list[ir.Expr], e: ast.Call) -> ir.Expr:
    intr = m.intrinsic
    if intr.min_profile == 3:
        needs_sm3 = intr.name.endswith("lod")
        if (needs_sm3 and ctx.shader_model < 3) or not ctx.has_derivatives:
            form = f"the {len(args)}-argument form of '{intr.name}'" if intr.name in (
                "tex1D", "tex2D", "tex3D", "texCUBE") else f"'{intr.name}'"
            ctx.codegen_error(E_NOT_IN_PROFILE, "cannot map expression to pixel shader instruction set: "
                              f"{form} is not available in {ctx.profile}; it needs ps_3_0", e.callee_span)
    converted = []
    for i, (a, t) in enumerate(zip(args, m.param_types, strict=True)):
        if i in intr.out_args:
            if not _require_out_arg(ctx, a):
                return error_expr(e.span)
            converted.append(a)
        else:
            converted.append(coerce(ctx, a, t))
    call = ir.IntrinsicCall(m.result, e.span, intr.name, converted, intr.out_args)
    for i in intr.out_args:
        note_assignment(ctx, converted[i], call)
    return call


def _require_out_arg(ctx: Ctx, a: ir.Expr) -> bool:
    problem = lvalue_problem(a)
    if problem is None:
        return True
    if not isinstance(a, _SIMPLE_ARGS):
        ctx.diags.error("X3025", "out parameters require l-value arguments", a.span)
    else:
        ctx.diags.error(problem[0], problem[1], a.span, *_why(a))
    return False


def _misplaced(ctx: Ctx, e: ast.Expr) -> ir.Expr:
    what = "an initializer list" if isinstance(e, ast.InitList) else "a sampler_state block"
    ctx.diags.error("X3000", f"{what} may only initialize a variable", e.span)
    return error_expr(e.span)


_DISPATCH = _Dispatch({
    ast.IntLiteral: _int,
    ast.FloatLiteral: _float,
    ast.BoolLiteral: _bool,
    ast.Name: _name,
    ast.Binary: _binary,
    ast.Unary: _unary,
    ast.Assign: _assign,
    ast.Conditional: _conditional,
    ast.Comma: _comma,
    ast.Call: _call,
    ast.Construct: _construct,
    ast.Cast: _cast,
    ast.Member: _member,
    ast.MethodCall: _method,
    ast.Index: _index,
    ast.InitList: _misplaced,
    ast.StateBlock: _misplaced,
})
EXPRESSIONS = _DISPATCH  # the table, for the statements' checker to call as the operators here do

__all__ = ["ERROR", "EXPRESSIONS", "check_expr", "coerce", "const_int", "kind_only", "require_lvalue", "resolve_type"]
