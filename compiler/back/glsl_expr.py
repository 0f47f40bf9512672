"""Expressions: one IR expression becomes one GLSL expression string.

Nothing here emits statements. Where a translation needs a value twice, or HLSL's evaluation
rules need both operands evaluated (`&&`, `||`, `?:` with side effects), the value goes to a
function-scope temporary through GLSL's comma operator, `(shz_t0 = x, f(shz_t0, shz_t0))`, or to
a helper function (arguments are evaluated exactly once, left to right). Temporaries are declared
at the top of the enclosing function by `FunctionEmitter`.

Every float result passes through `ModuleContext.rounded`, the one place where reduced-precision
rounding (fp16/fp24) goes, unless it is already a value of the format (`keeps_format`): a
variable, a selection from one, a negation, a float-to-float reshape, a call result.
Float literals are rounded once, in Python.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING

from .. import ir
from ..deadcode import is_zero_product
from ..ir_walk import has_effects
from ..types import (
    ArrayType,
    MatrixType,
    SamplerType,
    ScalarKind,
    ScalarType,
    StructType,
    Type,
    VectorType,
    VoidType,
    component_count,
    from_shape,
    shape,
    with_kind,
)
from .glsl_types import (
    UnsupportedError,
    gl_size,
    is_native_matrix,
    leaf_types,
    scalar_literal,
    type_name,
    vector_name,
)

if TYPE_CHECKING:
    from .glsl import ModuleContext

XYZW = "xyzw"
_SIMPLE = re.compile(r"^(?:[A-Za-z_][A-Za-z0-9_]*|[0-9.eE+-]+u?|true|false)$")


def is_simple(text: str) -> bool:
    """An identifier or literal: safe to repeat without re-evaluating anything."""
    return bool(_SIMPLE.match(text))


def same_lvalue(a: ir.Expr, b: ir.Expr) -> bool:
    """Structural equality of side-effect-free l-values (`i` in `i = i + 1`)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, ir.VarRef):
        return a.var is b.var  # type: ignore[attr-defined]
    if isinstance(a, ir.Swizzle):
        return a.components == b.components and same_lvalue(a.base, b.base)  # type: ignore[attr-defined]
    if isinstance(a, ir.Member):
        return a.field == b.field and same_lvalue(a.base, b.base)  # type: ignore[attr-defined]
    if isinstance(a, ir.Index):
        return same_lvalue(a.base, b.base) and same_lvalue(a.index, b.index)  # type: ignore[attr-defined]
    if isinstance(a, ir.Const):
        return a.value == b.value  # type: ignore[attr-defined]
    return False


_KEEPS_FORMAT = (
    ir.Const, ir.VarRef, ir.Swizzle, ir.Member, ir.Index, ir.MatrixElements, ir.Assign, ir.Sequence, ir.Select, ir.Call
)  # fmt: skip


def keeps_format(e: ir.Expr) -> bool:
    """Whether e's value is already rounded when its operands are (no shz_round needed).

    Literals are rounded in Python; variables hold rounded values; selections, negations and
    float-to-float reshapes move values unchanged; an assignment, a sequence or a select yields a
    rounded operand; a user function returns a rounded value (its return expression is rounded);
    abs, min, max, floor, ... of rounded values are values of the format.
    """
    if isinstance(e, _KEEPS_FORMAT):
        return True
    if isinstance(e, ir.Unary):
        return e.op in ("+", "-")
    if isinstance(e, ir.Convert):
        return _is_float_kind(e.operand.type)
    if isinstance(e, ir.Construct):
        return all(_is_float_kind(a.type) for a in e.args)
    if isinstance(e, ir.IntrinsicCall) and e.name in _EXACT_INTRINSICS:
        return all(_is_float_kind(a.type) for a in e.args)
    return False


# Intrinsics whose result is one of their float operands, or an integer no larger than one.
_EXACT_INTRINSICS = {"abs", "min", "max", "clamp", "saturate", "floor", "ceil", "trunc", "round", "step", "transpose"}


def _is_float_kind(t: Type) -> bool:
    return isinstance(t, ScalarType | VectorType | MatrixType) and t.kind.is_float


def is_scalar_like(t: Type) -> bool:
    return isinstance(t, ScalarType) or (isinstance(t, VectorType) and t.size == 1)


def column_type(t: MatrixType) -> VectorType:
    """The GLSL column of a native matrix: one HLSL row."""
    return VectorType(t.kind, t.cols)


def swizzle_text(text: str, comps: tuple[int, ...] | list[int], size: int) -> str:
    """`text.xy`; a scalar (size 1) repeats itself: `vec3(x)` for `.xxx`."""
    if size == 1:
        return text if len(comps) == 1 else f"vec{len(comps)}({text})"  # kind fixed by caller
    return f"{paren(text)}.{''.join(XYZW[c] for c in comps)}"


def paren(text: str) -> str:
    return text if is_simple(text) or _balanced_call(text) else f"({text})"


def _balanced_call(text: str) -> bool:
    """`f(...)` or `(...)` as one unit, e.g. `texture(s, uv)`: postfix operators bind to it."""
    m = re.match(r"^[A-Za-z_][A-Za-z0-9_]*(?:\[[0-9]+\])?\(|^\(", text)
    if not m or not text.endswith(")"):
        return False
    depth = 0
    for i, ch in enumerate(text):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0 and i != len(text) - 1:
                return False
    return True


class ExprEmitter:
    """Expression translation for one function body; `temp` allocates its temporaries."""

    def __init__(self, ctx: ModuleContext, names: Mapping[ir.Variable, str], temp: Callable[[Type], str]) -> None:
        self.ctx = ctx
        self.names = names
        self.temp = temp
        # Sub-expressions already evaluated into a temporary, by node identity: `a[i++] += 1` is
        # Assign(a[i++], a[i++] + 1) with the very same index node twice, evaluated once in HLSL.
        self.pinned: dict[int, str] = {}

    # ----------------------------------------------------------------------- helpers
    def tn(self, t: Type, span=None) -> str:
        return type_name(t, self.ctx.structs, span)

    def with_temp(self, text: str, t: Type, body: Callable[[str], str]) -> str:
        """`body(name)` with `text` evaluated once into a temporary (unless it is already simple)."""
        if is_simple(text):
            return body(text)
        name = self.temp(t)
        return f"({name} = {text}, {body(name)})"

    def elem(self, text: str, t: Type, r: int, c: int) -> str:
        """Element (r, c) of a numeric value; vectors are rows, scalars 1x1. `text` must be simple."""
        if is_native_matrix(t):
            return f"{text}[{r}][{c}]"
        cols = shape(t)[1]
        return text if gl_size(t) == 1 else f"{text}.{XYZW[r * cols + c]}"

    def components(self, text: str, t: Type) -> list[str]:
        """All components in row-major order. `text` must be simple."""
        rows, cols = shape(t)
        return [self.elem(text, t, r, c) for r in range(rows) for c in range(cols)]

    def build(self, t: Type, comps: list[str]) -> str:
        return comps[0] if len(comps) == 1 and gl_size_any(t) == 1 else f"{self.tn(t)}({', '.join(comps)})"

    def convert_kind(self, text: str, src: Type, dst_kind: ScalarKind) -> str:
        """The same shape with other components (GLSL constructors truncate float -> int toward 0)."""
        if _gl_kind_of(src) == _gl_kind_name(dst_kind):
            return text
        if is_native_matrix(src):
            raise UnsupportedError(f"conversion of {src} to a {dst_kind.hlsl_name} matrix")
        return f"{vector_name(dst_kind, gl_size(src))}({text})"

    # ----------------------------------------------------------------------- dispatch
    def ex(self, e: ir.Expr) -> str:
        if id(e) in self.pinned:
            return self.pinned[id(e)]
        method = getattr(self, "_" + type(e).__name__)
        text = method(e)
        if self.ctx.reduced is not None and not keeps_format(e):  # fp32 rounds nothing: no look
            text = self.ctx.rounded(text, e.type)
        return text

    def _Const(self, e: ir.Const) -> str:
        return self.const_text(e.type, list(e.value), e.span)

    def const_text(self, t: Type, values: list, span=None) -> str:
        if isinstance(t, ArrayType | StructType):
            parts = []
            pos = 0
            subtypes = [t.element] * t.length if isinstance(t, ArrayType) else [f.type for f in t.fields]
            for st in subtypes:
                n = sum(gl_count(lt) for lt in leaf_types(st))
                parts.append(self.const_text(st, values[pos : pos + n], span))
                pos += n
            return f"{self.tn(t, span)}({', '.join(parts)})"
        kind = t.kind  # type: ignore[attr-defined]
        lits = [scalar_literal(self.ctx.constant(v) if kind.is_float else v, kind) for v in values]
        if len(lits) == 1 and gl_size_any(t) == 1:
            return lits[0]
        if len(set(lits)) == 1 and not is_native_matrix(t):
            return f"{self.tn(t, span)}({lits[0]})"
        return f"{self.tn(t, span)}({', '.join(lits)})"

    def _VarRef(self, e: ir.VarRef) -> str:
        return self.names[e.var]

    def _Swizzle(self, e: ir.Swizzle) -> str:
        base = self.ex(e.base)
        size = gl_size(e.base.type) if not isinstance(e.base.type, ArrayType) else 1
        if size == 1:
            if len(e.components) == 1:
                return base
            return f"{self.tn(e.type)}({base})"
        return swizzle_text(base, e.components, size)

    def _MatrixElements(self, e: ir.MatrixElements) -> str:
        t = e.base.type
        return self.with_temp(
            self.ex(e.base), t, lambda m: self.build(e.type, [self.elem(m, t, r, c) for r, c in e.elements])
        )

    def _Index(self, e: ir.Index) -> str:
        bt = e.base.type
        if isinstance(bt, ArrayType) and isinstance(bt.element, SamplerType):
            return self.sampler_element(e)
        base = self.ex(e.base)
        index = self.ex(e.index)
        if isinstance(bt, MatrixType) and bt.rows == 1:
            return base  # the only row of a 1xC matrix is the whole vector
        if not isinstance(bt, ArrayType) and not is_native_matrix(bt) and gl_size(bt) == 1:
            return base
        return f"{paren(base)}[{index}]"

    def sampler_element(self, e: ir.Index) -> str:
        if not (isinstance(e.base, ir.VarRef) and isinstance(e.index, ir.Const)):
            raise UnsupportedError("sampler arrays can only be indexed with a constant", e.span)
        var = e.base.var
        if var.register is None:
            raise UnsupportedError(f"sampler array '{var.name}' has no register", e.span)
        return f"shz_s{var.register.index + int(e.index.value[0])}"

    def _Member(self, e: ir.Member) -> str:
        return f"{paren(self.ex(e.base))}.{self.ctx.field_name(e.field)}"

    def _Unary(self, e: ir.Unary) -> str:
        x = self.ex(e.operand)
        if e.op == "+":
            return x
        if e.op == "!":
            return f"(!{paren(x)})" if gl_size_any(e.type) == 1 else f"not({x})"
        return f"({e.op}{paren(x)})"

    def _Binary(self, e: ir.Binary) -> str:
        t = e.left.type
        kind = t.kind  # type: ignore[attr-defined]
        op = e.op
        if op in ("&&", "||"):
            return self.logical(e)
        if is_zero_product(e):  # fxc's 0, as the D3D9 back end writes it (what compiler.deadcode assumes)
            return self.const_text(e.type, [0] * component_count(e.type), e.span)
        left, right = self.ex(e.left), self.ex(e.right)
        if op in ("<", ">", "<=", ">=", "==", "!="):
            if is_native_matrix(t):
                raise UnsupportedError("comparisons of matrices give bool matrices, which GLSL lacks", e.span)
            if gl_size(t) == 1:
                return f"({left} {op} {right})"
            fn = {"<": "lessThan", ">": "greaterThan", "<=": "lessThanEqual", ">=": "greaterThanEqual",
                  "==": "equal", "!=": "notEqual"}[op]  # fmt: skip
            return f"{fn}({left}, {right})"
        if op in ("&", "|", "^") and kind is ScalarKind.BOOL:
            iv = vector_name(ScalarKind.INT, gl_size(t))
            return f"{self.tn(e.type)}({iv}({left}) {op} {iv}({right}))"
        if kind.is_float:
            if op == "%":
                return self.componentwise(lambda a, ts: self.ctx.helper("shz_fmod", self.tn(ts[0])) + f"({a[0]}, {a[1]})",
                                          [left, right], [t, t], e.type)  # fmt: skip
            if op == "*" and is_native_matrix(t):
                return f"matrixCompMult({left}, {right})"
            return f"({left} {op} {right})"
        if kind is ScalarKind.INT and op in ("/", "%"):
            name = "shz_idiv" if op == "/" else "shz_imod"
            return f"{self.ctx.helper(name, self.tn(t))}({left}, {right})"
        return f"({left} {op} {right})"

    def logical(self, e: ir.Binary) -> str:
        """HLSL's && and || evaluate both sides; GLSL's short-circuit (and are scalar only)."""
        left, right = self.ex(e.left), self.ex(e.right)
        t = self.tn(e.type)
        if gl_size_any(e.type) == 1 and not has_effects(e.right):
            return f"({left} {e.op} {right})"
        return f"{self.ctx.helper('shz_and' if e.op == '&&' else 'shz_or', t)}({left}, {right})"

    def _Select(self, e: ir.Select) -> str:
        cond, a, b = self.ex(e.condition), self.ex(e.if_true), self.ex(e.if_false)
        t = e.type
        if gl_size_any(e.condition.type) == 1:
            if has_effects(e.if_true) or has_effects(e.if_false):
                return f"{self.ctx.helper('shz_sel', self.tn(t))}({cond}, {a}, {b})"
            return f"({cond} ? {a} : {b})"
        if t.kind.is_float and not (has_effects(e.if_true) or has_effects(e.if_false)):  # type: ignore[attr-defined]
            return f"mix({b}, {a}, {cond})"  # an exact per-component select (never a blend)
        return f"{self.ctx.helper('shz_selv', self.tn(t))}({cond}, {a}, {b})"

    def _Convert(self, e: ir.Convert) -> str:
        src, dst = e.operand.type, e.type
        x = self.ex(e.operand)
        dst_kind = dst.kind  # type: ignore[attr-defined]
        mode = e.mode
        if mode is ir.ConvertMode.KIND or (shape(src) == shape(dst) and mode is not ir.ConvertMode.RESHAPE):
            return self.convert_kind(x, src, dst_kind)
        if mode is ir.ConvertMode.SPLAT:
            s = self.convert_kind(x, src, dst_kind)
            if is_native_matrix(dst):
                return f"({self.tn(dst)}(0.0) + {paren(s)})"  # matN(x) would be a diagonal matrix
            return s if gl_size(dst) == 1 else f"{self.tn(dst)}({s})"
        reshape = self.truncate if mode is ir.ConvertMode.TRUNCATE else self.reshape
        if not is_native_matrix(src):
            # Change the kind on the vector side: GLSL only has float matrices.
            src_kind = with_kind(src, dst_kind)
            return reshape(self.convert_kind(x, src, dst_kind), src_kind, dst)
        return self.convert_kind(reshape(x, src, dst), with_shape_of(src, dst), dst_kind)

    def truncate(self, x: str, src: Type, dst: Type) -> str:
        """Leading components (vectors) or the top-left block (matrices), in the source's kind."""
        target = with_shape_of(src, dst)
        if is_native_matrix(src) and is_native_matrix(dst):
            return f"{self.tn(target)}({x})"  # GLSL's matrix-from-matrix keeps the top-left block
        if isinstance(src, MatrixType) and isinstance(dst, MatrixType):
            rows, cols = shape(dst)
            return self.with_temp(
                x, src, lambda m: self.build(target, [self.elem(m, src, r, c) for r in range(rows) for c in range(cols)])
            )
        n = gl_size_any(dst)
        if is_native_matrix(src):
            return self.with_temp(x, src, lambda m: self.build(target, self.components(m, src)[:n]))
        if gl_size(src) == 1:
            return x
        return swizzle_text(x, tuple(range(n)), gl_size(src))

    def reshape(self, x: str, src: Type, dst: Type) -> str:
        """Same components in row-major order, other shape."""
        target = with_shape_of(src, dst)
        if not is_native_matrix(src) and not is_native_matrix(dst):
            return x  # both are the same GLSL vector
        if not is_native_matrix(src) or not is_native_matrix(dst):
            return f"{self.tn(target)}({x})"  # GLSL fills and reads matrices column by column: row-major here
        return self.with_temp(x, src, lambda m: self.build(target, self.components(m, src)))

    def _Construct(self, e: ir.Construct) -> str:
        t = e.type
        args = [self.ex(a) for a in e.args]
        if isinstance(t, ArrayType | StructType):
            return f"{self.tn(t, e.span)}({', '.join(args)})"
        if len(args) == 1 and gl_size_any(t) == 1:
            return args[0] if _gl_kind_of(e.args[0].type) == _gl_kind_of(t) else f"{self.tn(t)}({args[0]})"
        if is_native_matrix(t) and len(args) > 1 and any(is_native_matrix(a.type) for a in e.args):
            # GLSL forbids a matrix among other constructor arguments: pass its columns (HLSL rows).
            parts = []
            for a, text in zip(e.args, args, strict=True):
                if is_native_matrix(a.type):
                    name = self.temp(a.type) if not is_simple(text) else text
                    cols = [f"{name}[{i}]" for i in range(a.type.rows)]  # type: ignore[attr-defined]
                    if name != text:
                        cols[0] = f"({name} = {text}, {cols[0]})"
                    parts.extend(cols)
                else:
                    parts.append(text)
            args = parts
        return f"{self.tn(t, e.span)}({', '.join(args)})"

    def _Sequence(self, e: ir.Sequence) -> str:
        return "(" + ", ".join(self.ex(x) for x in e.exprs) + ")"

    # ----------------------------------------------------------------------- assignment
    def lvalue(self, e: ir.Expr) -> str:
        if isinstance(e, ir.VarRef):
            return self.names[e.var]
        if isinstance(e, ir.Swizzle):
            base = self.lvalue(e.base)
            if gl_size(e.base.type) == 1:
                return base
            return f"{base}.{''.join(XYZW[c] for c in e.components)}"
        if isinstance(e, ir.Index):
            bt = e.base.type
            base = self.lvalue(e.base)
            if isinstance(bt, MatrixType) and bt.rows == 1:
                return base
            if not isinstance(bt, ArrayType) and not is_native_matrix(bt) and gl_size(bt) == 1:
                return base
            return f"{base}[{self.ex(e.index)}]"
        if isinstance(e, ir.Member):
            return f"{self.lvalue(e.base)}.{self.ctx.field_name(e.field)}"
        raise UnsupportedError("this expression cannot be assigned to", e.span)

    def matrix_targets(self, e: ir.Expr) -> list[str] | None:
        """The GLSL l-values of each component of a MatrixElements target (or a swizzle of one)."""
        if isinstance(e, ir.MatrixElements):
            base = self.lvalue(e.base)
            return [self.elem(base, e.base.type, r, c) for r, c in e.elements]
        if isinstance(e, ir.Swizzle) and (inner := self.matrix_targets(e.base)) is not None:
            return [inner[c] for c in e.components]
        return None

    def _Assign(self, e: ir.Assign, as_statement: bool = False) -> str:
        if not has_effects(e.target):
            return self.assign(e, as_statement)
        prefix = []
        pinned = []
        node = e.target
        while isinstance(node, ir.Swizzle | ir.Index | ir.Member | ir.MatrixElements):
            if isinstance(node, ir.Index) and has_effects(node.index) and id(node.index) not in self.pinned:
                tmp = self.temp(node.index.type)
                prefix.append(f"{tmp} = {self.ex(node.index)}")
                self.pinned[id(node.index)] = tmp
                pinned.append(id(node.index))
            node = node.base
        try:
            text = self.assign(e, as_statement)
        finally:
            for key in pinned:
                del self.pinned[key]
        return "(" + ", ".join([*reversed(prefix), text]) + ")" if prefix else text

    def assign(self, e: ir.Assign, as_statement: bool) -> str:
        targets = self.matrix_targets(e.target)
        if targets is not None:
            value = self.ex(e.value)
            tmp = self.temp(e.type)
            n = len(targets)
            writes = [f"{t} = {tmp if n == 1 else f'{tmp}.{XYZW[i]}'}" for i, t in enumerate(targets)]
            if e.yields_old and not as_statement:
                old = self.temp(e.type)
                return f"({old} = {self.ex(e.target)}, {tmp} = {value}, {', '.join(writes)}, {old})"
            return f"({tmp} = {value}, {', '.join(writes)}, {tmp})"
        target = self.lvalue(e.target)
        if e.yields_old and not as_statement:
            v = e.value
            if (
                isinstance(v, ir.Binary)
                and v.op in ("+", "-")
                and same_lvalue(v.left, e.target)
                and isinstance(v.right, ir.Const)
                and set(v.right.value) == {1}
                and not is_native_matrix(e.type)
                and not (self.ctx.reduced is not None and e.type.kind.is_float)  # type: ignore[attr-defined]
            ):  # `x++`, unless a float must be rounded after the step
                return f"({target}{v.op}{v.op})"
            old = self.temp(e.type)
            return f"({old} = {target}, {target} = {self.ex(v)}, {old})"
        text = f"{target} = {self.ex(e.value)}"
        return text if as_statement else f"({text})"

    def statement(self, e: ir.Expr) -> str:
        """An expression evaluated for its effects only (the body of an ExprStmt or a `for` step)."""
        if isinstance(e, ir.Assign):
            return self._Assign(e, as_statement=True)
        return self.ex(e)

    # ----------------------------------------------------------------------- calls
    def _Call(self, e: ir.Call) -> str:
        directions = [p.direction for p in e.function.params]
        return self.call_with_outs(self.ctx.function_name(e.function), e.args, directions, e.type)

    def call_with_outs(self, fn: str, args: list[ir.Expr], directions: list[ir.Direction], rtype: Type) -> str:
        """`fn(args)`; out/inout arguments that are not GLSL l-values go through temporaries."""
        texts: list[str] = []
        before: list[str] = []
        after: list[str] = []
        for arg, d in zip(args, directions, strict=True):
            if d is ir.Direction.IN:
                texts.append(self.ex(arg))
                continue
            targets = self.matrix_targets(arg)
            if targets is None:
                texts.append(self.lvalue(arg))
                continue
            tmp = self.temp(arg.type)
            if d is ir.Direction.INOUT:
                before.append(f"{tmp} = {self.ex(arg)}")
            n = len(targets)
            after.extend(f"{t} = {tmp if n == 1 else f'{tmp}.{XYZW[i]}'}" for i, t in enumerate(targets))
            texts.append(tmp)
        call = f"{fn}({', '.join(texts)})"
        if not after:
            return call
        if isinstance(rtype, VoidType):
            return "(" + ", ".join([*before, call, *after]) + ")"
        result = self.temp(rtype)
        return "(" + ", ".join([*before, f"{result} = {call}", *after, result]) + ")"

    def _IntrinsicCall(self, e: ir.IntrinsicCall) -> str:
        from .glsl_intrinsics import intrinsic

        return intrinsic(self, e)

    def componentwise(
        self, fn: Callable[[list[str], list[Type]], str], args: list[str], types: list[Type], rtype: Type
    ) -> str:
        """fn on vectors and scalars; on native matrices, column by column (GLSL's are not generic)."""
        if not is_native_matrix(rtype):
            return fn(args, types)
        assert isinstance(rtype, MatrixType)
        names: list[str] = []
        prefix: list[str] = []
        for text, t in zip(args, types, strict=True):
            if is_simple(text):
                names.append(text)
            else:
                tmp = self.temp(t)
                prefix.append(f"{tmp} = {text}")
                names.append(tmp)
        cols = []
        for i in range(rtype.rows):
            cargs = [f"{n}[{i}]" if is_native_matrix(t) else n for n, t in zip(names, types, strict=True)]
            ctypes = [column_type(t) if is_native_matrix(t) else t for t in types]  # type: ignore[arg-type]
            cols.append(fn(cargs, ctypes))
        body = f"{self.tn(rtype)}({', '.join(cols)})"
        return "(" + ", ".join([*prefix, body]) + ")" if prefix else body


def gl_size_any(t: Type) -> int:
    """Components of the GLSL value (native matrices count all)."""
    if is_native_matrix(t):
        rows, cols = shape(t)
        return rows * cols
    return gl_size(t)


def gl_count(t: Type) -> int:
    rows, cols = shape(t)
    return rows * cols


def _gl_kind_name(kind: ScalarKind) -> str:
    return vector_name(kind, 1)


def _gl_kind_of(t: Type) -> str:
    return _gl_kind_name(t.kind)  # type: ignore[attr-defined]


def with_shape_of(src: Type, dst: Type) -> Type:
    """dst's shape with src's component kind."""
    rows, cols = shape(dst)
    prefer_vector = not isinstance(dst, MatrixType)
    t = from_shape(src.kind, rows, cols, prefer_vector)  # type: ignore[attr-defined]
    if isinstance(dst, VectorType) and dst.size == 1:
        return VectorType(src.kind, 1)  # type: ignore[attr-defined]
    return t
