"""Numeric building blocks of lowering, as fxc expands them into D3D9 instructions.

Booleans become `cmp` selections (D3D9 has no compare instructions in pixel shaders: `cmp d, a,
b, c` is `a >= 0 ? b : c`); integers are floats, truncated where HLSL truncates; divisions are
reciprocals (`rcp` works on one component, so a vector costs one per distinct component) times
the dividend. The semantics are the reference back end's (compiler/back/reference_math.py).
"""

from __future__ import annotations

import math

from .asm import Op
from .builder import Builder
from .values import Comp, Cond, CondComp, Num, RegComp, cond_literal, f32, is_literal, negate

INV_TWO_PI = f32(1 / (2 * math.pi))
TWO_PI = f32(2 * math.pi)
PI = f32(math.pi)
INT_BIAS = f32(1 + 2**-20)  # integer quotients: a * rcp(b) a few ulps below an exact integer still truncate right


class Ops:
    """Mixed into the lowering: `self.b` is its Builder."""

    b: Builder

    # ------------------------------------------------------------------ booleans
    def negabs(self, c: Comp) -> Comp:
        """-|c| (the `cmp` operand of an equality test): a source modifier in ps_3_0, `abs` in ps_2_0."""
        if is_literal(c):
            return -abs(c)  # type: ignore[arg-type]
        if self.b.sm3:
            return RegComp(c.reg, c.comp, True, True)  # type: ignore[union-attr]
        return negate(self.b.componentwise(Op.ABS, [(c,)])[0])

    def absolute(self, v: Num) -> Num:
        if self.b.sm3:
            return tuple(abs(c) if is_literal(c) else c.absolute() for c in v)  # type: ignore[union-attr]
        todo = [c for c in v if not is_literal(c) and not c.abs]  # type: ignore[union-attr]
        if not todo:
            return tuple(abs(c) if is_literal(c) else c for c in v)  # type: ignore[arg-type]
        out = dict(zip(todo, self.b.componentwise(Op.ABS, [tuple(todo)]), strict=True))
        return tuple(abs(c) if is_literal(c) else out.get(c, c) for c in v)  # type: ignore[arg-type]

    def select(self, cond: Cond, a: Num, b: Num) -> Num:
        """Per component `cond ? a : b` with one `cmp` (lanes with a known condition cost nothing)."""
        n = len(a)
        comps = cond.comps if len(cond.comps) == n else cond.comps[:1] * n
        s0: list[Comp] = []
        s1: list[Comp] = []
        s2: list[Comp] = []
        for k in range(n):
            cc = comps[k]
            if isinstance(cc, bool) or isinstance(cc.value, float):  # known: what cond_literal knows
                s0.append(0.0 if cond_literal(cc) else -1.0)
                s1.append(a[k])
                s2.append(b[k])
                continue
            if cc.test == "ge":
                s0.append(cc.value), s1.append(a[k]), s2.append(b[k])
            elif cc.test == "lt":
                s0.append(cc.value), s1.append(b[k]), s2.append(a[k])
            elif cc.test == "eq":
                s0.append(self.negabs(cc.value)), s1.append(a[k]), s2.append(b[k])
            else:
                s0.append(self.negabs(cc.value)), s1.append(b[k]), s2.append(a[k])
        return self.b.componentwise(Op.CMP, [tuple(s0), tuple(s1), tuple(s2)])

    def bool_number(self, cond: Cond) -> Num:
        """A condition as 0.0/1.0 (what a bool holds when it is used as a number)."""
        n = len(cond.comps)
        out = self.select(cond, (1.0,) * n, (0.0,) * n)
        for c, cc in zip(out, cond.comps, strict=True):
            if isinstance(c, RegComp) and isinstance(cc, CondComp):
                self.known_bool[c] = cc
        return out

    def number_bool(self, v: Num) -> Cond:
        """A number as a condition: true when it is not zero."""
        out: list[CondComp | bool] = []
        for c in v:
            if is_literal(c):
                out.append(c != 0.0)
            elif c in self.known_bool:
                out.append(self.known_bool[c])  # a 0/1 made from a condition: that condition
            elif isinstance(c, RegComp) and c.neg and RegComp(c.reg, c.comp) in self.known_bool:
                out.append(self.known_bool[RegComp(c.reg, c.comp)])
            else:
                out.append(CondComp(c, "ne"))
        return Cond(tuple(out))

    def cond_and(self, a: Cond, b: Cond) -> Cond:
        """a && b (HLSL evaluates both): `a ? b : 0`, true when positive."""
        n = max(len(a.comps), len(b.comps))
        a, b = _widen(a, n), _widen(b, n)
        if all(cond_literal(c) is not None for c in a.comps):
            return Cond(tuple(bc if cond_literal(ac) else False for ac, bc in zip(a.comps, b.comps, strict=True)))
        picked = self.select(a, self.bool_number(b), (0.0,) * n)
        return Cond(tuple(CondComp(negate(c), "lt") if not is_literal(c) else c > 0 for c in picked))

    def cond_or(self, a: Cond, b: Cond) -> Cond:
        n = max(len(a.comps), len(b.comps))
        a, b = _widen(a, n), _widen(b, n)
        if all(cond_literal(c) is not None for c in a.comps):
            return Cond(tuple(True if cond_literal(ac) else bc for ac, bc in zip(a.comps, b.comps, strict=True)))
        picked = self.select(a, (1.0,) * n, self.bool_number(b))
        return Cond(tuple(CondComp(negate(c), "lt") if not is_literal(c) else c > 0 for c in picked))

    @staticmethod
    def cond_not(c: Cond) -> Cond:
        return Cond(tuple(not x if isinstance(x, bool) else x.inverted() for x in c.comps))

    def compare(self, op: str, a: Num, b: Num) -> Cond:
        """a < b, a >= b, ... as tests of a - b (or b - a) against zero."""
        d = self.b.componentwise(Op.ADD, [a, tuple([negate(c) for c in b])])
        if op == ">=":
            return Cond(tuple([CondComp(c, "ge") for c in d]))
        if op == "<":
            return Cond(tuple([CondComp(c, "lt") for c in d]))
        if op == ">":
            return Cond(tuple([CondComp(negate(c), "lt") for c in d]))
        if op == "<=":
            return Cond(tuple([CondComp(negate(c), "ge") for c in d]))
        return Cond(tuple([CondComp(c, "eq" if op == "==" else "ne") for c in d]))

    # ------------------------------------------------------------------ rounding
    def frac(self, v: Num) -> Num:
        return self.b.componentwise(Op.FRC, [v])

    def floor(self, v: Num) -> Num:
        return self.b.componentwise(Op.ADD, [v, tuple(negate(c) for c in self.frac(v))])

    def ceil(self, v: Num) -> Num:
        neg = tuple(negate(c) for c in v)
        return self.b.componentwise(Op.ADD, [v, self.frac(neg)])

    def trunc(self, v: Num) -> Num:
        """Toward zero: sign(v) * floor(|v|), the floor chosen by a cmp on v."""
        if all(is_literal(c) for c in v):
            return tuple(f32(float(math.trunc(c))) if math.isfinite(c) else c for c in v)  # type: ignore[arg-type]
        mag = self.absolute(v)
        down = self.floor(mag)
        return self.b.componentwise(Op.CMP, [v, down, tuple(negate(c) for c in down)])

    def round_away(self, v: Num) -> Num:
        """Half away from zero (the reference's round): sign(v) * floor(|v| + 0.5)."""
        half = self.b.componentwise(Op.ADD, [self.absolute(v), (0.5,) * len(v)])
        down = self.floor(half)
        return self.b.componentwise(Op.CMP, [v, down, tuple(negate(c) for c in down)])

    def sign(self, v: Num) -> Num:
        n = len(v)
        positive = self.b.componentwise(Op.CMP, [tuple(negate(c) for c in v), (0.0,) * n, (1.0,) * n])
        return self.b.componentwise(Op.CMP, [v, positive, (-1.0,) * n])

    # ------------------------------------------------------------------ division
    def reciprocal(self, v: Num) -> Num:
        computed = self.b.scalars(Op.RCP, v)
        return tuple([f32(1.0 / c) if is_literal(c) and c != 0 else r for c, r in zip(v, computed, strict=True)])  # type: ignore[operator]

    def divide(self, a: Num, b: Num) -> Num:
        """a / b: by a literal a multiplication by its reciprocal, else rcp per component and a mul."""
        return self.b.componentwise(Op.MUL, [a, self.reciprocal(b)])

    def int_divide(self, a: Num, b: Num) -> Num:
        q = self.b.componentwise(Op.MUL, [self.divide(a, b), (INT_BIAS,) * len(a)])
        return self.trunc(q)

    def int_remainder(self, a: Num, b: Num) -> Num:
        """a - b * (a / b), the quotient truncated: the dividend's sign, as HLSL."""
        q = self.int_divide(a, b)
        return self.b.componentwise(Op.MAD, [tuple(negate(c) for c in q), b, a])

    def fmod(self, a: Num, b: Num) -> Num:
        """fxc's fmod: frac(|a / b|) with a's sign, times b (truncates toward zero)."""
        d = self.divide(a, b)
        f = self.frac(self.absolute(d))
        signed = self.b.componentwise(Op.CMP, [d, f, tuple(negate(c) for c in f)])
        return self.b.componentwise(Op.MUL, [signed, b])

    # ------------------------------------------------------------------ powers and logarithms
    def sqrt(self, v: Num) -> Num:
        """rcp(rsq(|v|)): sqrt(0) = 1/inf = 0, sqrt(-4) = 2, as fxc compiles it."""
        roots = self.b.scalars(Op.RCP, self.b.scalars(Op.RSQ, v))
        return tuple(f32(math.sqrt(abs(c))) if is_literal(c) else r for c, r in zip(v, roots, strict=True))  # type: ignore[arg-type]

    def pow(self, x: Num, y: Num) -> Num:
        """exp2(y * log2(|x|)); literal exponents 2, 4 and 0.5 are multiplications or a sqrt."""
        if all(is_literal(c) for c in y) and len(set(y)) == 1:
            e = y[0]
            if e == 2.0:
                return self.b.componentwise(Op.MUL, [x, x])
            if e == 4.0:
                sq = self.b.componentwise(Op.MUL, [x, x])
                return self.b.componentwise(Op.MUL, [sq, sq])
            if e == 0.5:
                return self.sqrt(x)
        logs = self.b.scalars(Op.LOG, x)
        return self.b.scalars(Op.EXP, self.b.componentwise(Op.MUL, [y, logs]))

    # ------------------------------------------------------------------ trigonometry
    def sincos(self, angle: Num) -> tuple[Num, Num]:
        """(cos, sin): the angle reduced to [-pi, pi] (mad, frc, mad), then one sincos per component."""
        if all(is_literal(c) for c in angle):
            return (tuple(f32(math.cos(c)) for c in angle), tuple(f32(math.sin(c)) for c in angle))  # type: ignore[arg-type]
        n = len(angle)
        t = self.b.componentwise(Op.MAD, [angle, (INV_TWO_PI,) * n, (0.5,) * n])
        t = self.frac(t)
        t = self.b.componentwise(Op.MAD, [t, (TWO_PI,) * n, (-PI,) * n])
        cos: list[Comp] = []
        sin: list[Comp] = []
        for c in t:
            if is_literal(c):
                cos.append(f32(math.cos(c))), sin.append(f32(math.sin(c)))  # type: ignore[arg-type]
                continue
            cols: list = [[c]]
            if not self.b.sm3:
                from ... import d3d9_bytecode as bc

                cols += [list(map(f32, bc.SINCOS_CONST1)), list(map(f32, bc.SINCOS_CONST2))]
            r = self.b.fixed(Op.SINCOS, cols, 2, aligned=True)
            cos.append(r[0]), sin.append(r[1])
        return tuple(cos), tuple(sin)


def _widen(c: Cond, n: int) -> Cond:
    return c if len(c.comps) == n else Cond(c.comps[:1] * n)
