"""Lowering IR expressions to component values (mixed into lower.Lowering).

Integers and bools are floats in these shader models: int arithmetic is float arithmetic,
conversions to int truncate toward zero (a `frc`-based sequence), `/` and `%` of ints truncate
their quotient, bools are conditions (values.Cond) or 0/1. D3D9 has no bitwise instructions:
`& | ^ ~ << >>` get fxc's X3535.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ... import ir
from ...types import ArrayType, MatrixType, ScalarKind, StructType, Type, component_count, shape
from .asm import Op
from .values import Agg, Comp, Cond, CondComp, Num, RegComp, f32, is_literal, negate

_BITWISE = {"&", "|", "^", "<<", ">>"}
_HALF, _BOOL = ScalarKind.HALF, ScalarKind.BOOL  # (an enum member read from its class costs a lookup more)
_SPLAT, _TRUNCATE = ir.ConvertMode.SPLAT, ir.ConvertMode.TRUNCATE
_UNIFORM = ir.VarKind.UNIFORM
_AGGREGATES = (ArrayType, StructType)  # (a tuple: `ArrayType | StructType` builds a union at every test)
_COMPARISONS = {"<", ">", "<=", ">=", "==", "!="}


def _kind(t: Type) -> ScalarKind | None:
    return getattr(t, "kind", None)


def _is_int(t: Type) -> bool:
    k = _kind(t)
    return k is not None and k.is_integer


class Exprs:
    """Expression lowering; `self` is the Lowering."""

    # ------------------------------------------------------------------ entry points
    def ex(self, e: ir.Expr):  # -> Value
        handler = self.handlers.get(type(e))  # type: ignore[attr-defined]
        if handler is None:
            from .lower import BackendError

            raise BackendError("SZ3100", f"the D3D9 back end cannot compile a {type(e).__name__}", e.span)
        # fxc computes `half` values at partial precision (_pp): each expression sets the builder's
        # precision for its own instructions, its operands theirs as they are lowered
        b = self.b  # type: ignore[attr-defined]
        partial = getattr(e.type, "kind", None) is _HALF
        if partial is b.partial:
            return handler(self, e)
        outer, b.partial = b.partial, partial
        try:
            return handler(self, e)
        finally:
            b.partial = outer

    def num(self, e: ir.Expr) -> Num:
        v = self.ex(e)
        return self.bool_number(v) if v.__class__ is Cond else v  # (Cond has no subclass: no isinstance call)

    def cond(self, e: ir.Expr) -> Cond:
        v = self.ex(e)
        return v if isinstance(v, Cond) else self.number_bool(v)

    def as_num(self, v) -> Num:  # a Value known to be numeric or bool
        return self.bool_number(v) if isinstance(v, Cond) else v

    def error(self, code: str, message: str, span: object):
        from .lower import BackendError

        return BackendError(code, message, span)

    # ------------------------------------------------------------------ leaves
    def _Const(self, e: ir.Const):
        # a literal's value is the same every time (unrolled loops read the same literals again)
        value = self.consts.get(id(e))  # type: ignore[attr-defined]
        if value is None:
            value = self.consts[id(e)] = self.unflatten(e.type, e.value)  # type: ignore[attr-defined]
        return value

    def unflatten(self, t: Type, values: Sequence):
        if isinstance(t, ArrayType):
            n = component_count(t.element)
            return Agg(tuple(self.unflatten(t.element, values[i * n:(i + 1) * n]) for i in range(t.length)))
        if isinstance(t, StructType):
            items, at = [], 0
            for f in t.fields:
                n = component_count(f.type)
                items.append(self.unflatten(f.type, values[at:at + n]))
                at += n
            return Agg(tuple(items))
        if _kind(t) is _BOOL:
            return Cond(tuple(bool(v) for v in values))
        return tuple([f32(float(v)) for v in values])

    def _VarRef(self, e: ir.VarRef):
        # a variable assigned already (most reads): its value, without var_value's other checks
        var = e.var
        if var.kind is not _UNIFORM:  # (a uniform's value is its registers, whatever env holds)
            value = self.env.get(id(var))  # type: ignore[attr-defined]
            if value is not None:
                return value
        return self.var_value(var, e.span)  # type: ignore[attr-defined]

    # ------------------------------------------------------------------ selections
    def _Swizzle(self, e: ir.Swizzle):
        base = self.ex(e.base)
        if isinstance(base, Cond):
            return Cond(tuple([base.comps[i] for i in e.components]))
        return tuple([base[i] for i in e.components])

    def _MatrixElements(self, e: ir.MatrixElements):
        base = self.ex(e.base)
        cols = shape(e.base.type)[1]
        if isinstance(base, Cond):
            return Cond(tuple(base.comps[r * cols + c] for r, c in e.elements))
        return tuple(base[r * cols + c] for r, c in e.elements)

    def _Member(self, e: ir.Member):
        st = e.base.type
        assert isinstance(st, StructType)
        index = [f.name for f in st.fields].index(e.field)
        return self.ex(e.base).items[index]

    def _Index(self, e: ir.Index):
        base = self.ex(e.base)
        index = self.num(e.index)[0]
        if is_literal(index):
            return _element(base, e.base.type, int(index))
        t = e.base.type
        from .asm import Fixed

        if isinstance(t, ArrayType) and any(isinstance(x, Fixed) for x in base.items):
            raise self.error("X3512", "sampler array index must be a literal expression", e.span)
        count = t.length if isinstance(t, ArrayType) else shape(t)[0] if isinstance(t, MatrixType) else component_count(t)
        result = _element(base, t, 0)
        for k in range(1, count):  # a compare/select per element, as fxc expands a dynamic read
            hit = self.compare("==", (index,), (float(k),))
            result = self.merge_value(hit, _element(base, t, k), result)
        return result

    # ------------------------------------------------------------------ operators
    def _Unary(self, e: ir.Unary):
        if e.op == "~":
            raise self.error("X3535", "Bitwise operations not supported on legacy targets.", e.span)
        if e.op == "!":
            return self.cond_not(self.cond(e.operand))
        v = self.num(e.operand)
        if e.op == "-":
            return tuple([negate(c) for c in v])
        return v

    def _Binary(self, e: ir.Binary):
        op = e.op
        if op in _BITWISE:
            raise self.error("X3535", "Bitwise operations not supported on legacy targets.", e.span)
        if op in ("&&", "||"):
            a, b = self.cond(e.left), self.cond(e.right)
            return self.cond_and(a, b) if op == "&&" else self.cond_or(a, b)
        a, b = self.num(e.left), self.num(e.right)
        if op == "+":
            return self.b.componentwise(Op.ADD, [a, b])
        if op == "*":
            return self.b.componentwise(Op.MUL, [a, b])
        if op == "-":
            return self.b.componentwise(Op.ADD, [a, tuple([negate(c) for c in b])])
        if op in _COMPARISONS:
            return self.compare(op, a, b)
        ints = _is_int(e.left.type)
        if op == "/":
            if ints:
                if all(is_literal(c) and c != 0 for c in a + b):
                    return tuple(f32(float(_int_div(x, y))) for x, y in zip(a, b, strict=True))
                return self.int_divide(a, b)
            return self.divide(a, b)
        if op == "%":
            if all(is_literal(c) and c != 0 for c in b) and all(is_literal(c) for c in a):
                return tuple(f32(math.fmod(x, y)) for x, y in zip(a, b, strict=True))  # type: ignore[arg-type]
            return self.int_remainder(a, b) if ints else self.fmod(a, b)
        raise self.error("SZ3100", f"operator '{op}' is not supported by the D3D9 back end", e.span)

    def _Select(self, e: ir.Select):
        c = self.cond(e.condition)
        a, b = self.ex(e.if_true), self.ex(e.if_false)
        return self.merge_value(c, a, b)

    # ------------------------------------------------------------------ conversions
    def _Convert(self, e: ir.Convert):
        v = self.ex(e.operand)
        src, dst = e.operand.type, e.type
        if isinstance(dst, _AGGREGATES):
            return v
        v = self.convert_kind(v, _kind(src), _kind(dst))
        mode = e.mode
        if mode is not _SPLAT and mode is not _TRUNCATE:  # a kind or a shape: the components as they are
            return v
        comps = v.comps if isinstance(v, Cond) else v
        if mode is _SPLAT:
            comps = comps[:1] * component_count(dst)
        elif isinstance(src, MatrixType) and isinstance(dst, MatrixType):
            comps = tuple(comps[r * src.cols + c] for r in range(dst.rows) for c in range(dst.cols))
        else:
            comps = comps[:component_count(dst)]
        return Cond(comps) if isinstance(v, Cond) else comps

    def convert_kind(self, v, src: ScalarKind | None, dst: ScalarKind | None):
        if src is None or dst is None or src == dst:
            return v
        if dst is _BOOL:
            return v if isinstance(v, Cond) else self.number_bool(v)
        if isinstance(v, Cond):
            return self.bool_number(v)
        if dst.is_integer and src.is_float:
            return self.trunc(v)
        return v

    def _Construct(self, e: ir.Construct):
        if isinstance(e.type, _AGGREGATES):
            return Agg(tuple([self.ex(a) for a in e.args]))
        parts = [self.ex(a) for a in e.args]
        if _kind(e.type) is _BOOL and all(isinstance(p, Cond) for p in parts):
            return Cond(tuple(c for p in parts for c in p.comps))
        out: list[Comp] = []
        for p in parts:
            out.extend(self.bool_number(p) if isinstance(p, Cond) else p)  # (as_num, without the call)
        return tuple(out)

    # ------------------------------------------------------------------ calls and assignments
    def _Call(self, e: ir.Call):
        fn = e.function
        args = []
        for a, p in zip(e.args, fn.params, strict=True):
            args.append(self.zero(p.type) if p.direction is ir.Direction.OUT else self.ex(a))
        result = self.call(fn, args)
        for a, p in zip(e.args, fn.params, strict=True):
            if p.direction is not ir.Direction.IN:
                self.store(a, self.env.get(id(p), self.zero(p.type)))
        return result if result is not None else ()

    def _IntrinsicCall(self, e: ir.IntrinsicCall):
        return self.intrinsic(e)

    def _Assign(self, e: ir.Assign):
        old = self.ex(e.target) if e.yields_old else None
        self.store(e.target, self.ex(e.value))
        return old if e.yields_old else self.ex(e.target)

    def _Sequence(self, e: ir.Sequence):
        value = ()
        for x in e.exprs:
            value = self.ex(x)
        return value

    def store(self, target: ir.Expr, value) -> None:
        """Assign to an l-value: the variable gets its new whole value (components replaced)."""
        steps = []
        node = target
        while not isinstance(node, ir.VarRef):
            if isinstance(node, ir.Swizzle):
                steps.append(("comps", list(node.components)))
            elif isinstance(node, ir.MatrixElements):
                cols = shape(node.base.type)[1]
                steps.append(("comps", [r * cols + c for r, c in node.elements]))
            elif isinstance(node, ir.Index):
                index = self.num(node.index)[0]
                if not is_literal(index):
                    raise self.error("X3500", "array reference cannot be used as an l-value; not natively "
                                     "addressable", node.span)
                steps.append(("index", (int(index), node.base.type)))
            elif isinstance(node, ir.Member):
                st = node.base.type
                steps.append(("member", [f.name for f in st.fields].index(node.field)))  # type: ignore[union-attr]
            else:
                raise self.error("X3025", "l-value specifies const object", node.span)
            node = node.base  # type: ignore[attr-defined]
        var = node.var
        steps.reverse()
        old = self.var_value(var, target.span)
        self.set_var(id(var), _replace(self, old, steps, value))


def _int_div(a: float, b: float) -> int:
    q = abs(int(a)) // abs(int(b))
    return q if (a >= 0) == (b >= 0) else -q


def _element(base, t: Type, i: int):
    """Element i of an array, component i of a vector, row i of a matrix."""
    if isinstance(t, ArrayType):
        return base.items[min(max(i, 0), t.length - 1)]
    comps = base.comps if isinstance(base, Cond) else base
    if isinstance(t, MatrixType):
        cols = t.cols
        i = min(max(i, 0), t.rows - 1)
        part = comps[i * cols:(i + 1) * cols]
    else:
        part = comps[min(max(i, 0), len(comps) - 1):][:1]
    return Cond(part) if isinstance(base, Cond) else part


def _replace(lw, old, steps: list, value):
    """`old` with the part the steps lead to replaced by `value`."""
    if not steps:
        return value
    kind, arg = steps[0]
    if kind == "member":
        items = list(old.items)
        items[arg] = _replace(lw, items[arg], steps[1:], value)
        return Agg(tuple(items))
    if kind == "index":
        i, t = arg
        if isinstance(old, Agg):
            items = list(old.items)
            items[i] = _replace(lw, items[i], steps[1:], value)
            return Agg(tuple(items))
        n = t.cols if isinstance(t, MatrixType) else 1
        positions = list(range(i * n, i * n + n))
        part = _replace(lw, _pick(old, positions), steps[1:], value)
        return _put(lw, old, positions, part)
    positions = arg
    part = _replace(lw, _pick(old, positions), steps[1:], value)
    return _put(lw, old, positions, part)


def _pick(v, positions: list[int]):
    if isinstance(v, Cond):
        return Cond(tuple(v.comps[p] for p in positions))
    return tuple(v[p] for p in positions)


def _put(lw, old, positions: list[int], part):
    if isinstance(old, Cond) and isinstance(part, Cond):
        comps = list(old.comps)
        for p, c in zip(positions, part.comps, strict=True):
            comps[p] = c
        return Cond(tuple(comps))
    base = list(lw.as_num(old))
    for p, c in zip(positions, lw.as_num(part), strict=True):
        base[p] = c
    return tuple(base)


__all__ = ["Exprs", "CondComp", "RegComp"]
