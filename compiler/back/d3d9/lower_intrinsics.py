"""HLSL intrinsics as fxc expands them into D3D9 instructions (mixed into lower.Lowering).

The semantics are the reference back end's (reference_math.py): pow is exp2(y * log2|x|), sqrt is
rcp(rsq(|x|)), logarithms take |x|, fmod truncates, round rounds half away from zero. Where fxc
uses a polynomial (atan, atan2, asin, acos) the polynomials stay within 1e-4 of the exact
functions. Texture functions become texld (texldp, texldb), texldl, texldd; clip becomes texkill.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

from ... import d3d9_bytecode as bc
from ... import ir
from ...types import MatrixType, SamplerDim, SamplerType, ScalarType, VectorType, shape
from .asm import Fixed, Op
from .values import Comp, Cond, CondComp, Num, RegComp, f32, is_literal, negate

LOG2_E = f32(1 / math.log(2))
LN_2 = f32(math.log(2))
LOG10_2 = f32(math.log10(2))
HALF_PI = f32(math.pi / 2)
PI = f32(math.pi)
FLT_MAX = f32(3.4028234663852886e38)
ATAN = tuple(map(f32, (-0.0134804, 0.0574773, -0.121239, 0.1956359, -0.3329946, 0.9999956)))
ACOS = tuple(map(f32, (-0.0187293, 0.0742610, -0.2121144, 1.5707288)))

_TEXTURES = (("tex1D", SamplerDim.D1), ("tex2D", SamplerDim.D2), ("tex3D", SamplerDim.D3), ("texCUBE", SamplerDim.CUBE))


class Intrinsics:
    """Intrinsic lowering; `self` is the Lowering."""

    def intrinsic(self, e: ir.IntrinsicCall):
        name = e.name
        if name.startswith("tex"):
            return self.texture(e)
        handler = _intrinsic_methods(type(self)).get(name)
        if handler is None:
            raise self.error("X4532", f"cannot map expression to pixel shader instruction set ('{name}')", e.span)
        return handler(self, e)

    def _args(self, e: ir.IntrinsicCall) -> list[Num]:
        return [self.num(a) for a in e.args]

    def _splat(self, v: Num, n: int) -> Num:
        return v if len(v) == n else v[:1] * n

    # ------------------------------------------------------------------ component-wise
    def _cw(self, op: Op, e: ir.IntrinsicCall, sat: bool = False) -> Num:
        args = self._args(e)
        n = max(map(len, args))
        return self.b.componentwise(op, [a if len(a) == n else a[:1] * n for a in args], sat=sat)  # (_splat)

    def _i_abs(self, e):
        return self.absolute(self.num(e.args[0]))

    def _i_min(self, e):
        return self._cw(Op.MIN, e)

    def _i_max(self, e):
        return self._cw(Op.MAX, e)

    def _i_saturate(self, e):
        return self.b.componentwise(Op.MOV, [self.num(e.args[0])], sat=True)

    def _i_clamp(self, e):
        x, lo, hi = self._args(e)
        if all(c == 0.0 and is_literal(c) for c in lo) and all(c == 1.0 and is_literal(c) for c in hi):
            return self.b.componentwise(Op.MOV, [x], sat=True)
        return self.b.componentwise(Op.MIN, [self.b.componentwise(Op.MAX, [x, lo]), hi])

    def _i_frac(self, e):
        return self.frac(self.num(e.args[0]))

    def _i_floor(self, e):
        return self.floor(self.num(e.args[0]))

    def _i_ceil(self, e):
        return self.ceil(self.num(e.args[0]))

    def _i_trunc(self, e):
        return self.trunc(self.num(e.args[0]))

    def _i_round(self, e):
        return self.round_away(self.num(e.args[0]))

    def _i_sign(self, e):
        return self.sign(self.num(e.args[0]))

    def _i_step(self, e):
        a, x = self._args(e)
        n = len(x)
        return self.select(self.compare(">=", x, self._splat(a, n)), (1.0,) * n, (0.0,) * n)

    def _i_lerp(self, e):
        a, b, t = self._args(e)
        d = self.b.componentwise(Op.ADD, [b, tuple(negate(c) for c in a)])
        return self.b.componentwise(Op.MAD, [t, d, a])

    def _i_smoothstep(self, e):
        a, b, x = self._args(e)
        n = len(x)
        span = self.b.componentwise(Op.ADD, [b, tuple(negate(c) for c in a)])
        offset = self.b.componentwise(Op.ADD, [x, tuple(negate(c) for c in a)])
        t = self.b.componentwise(Op.MUL, [offset, self.reciprocal(span)], sat=True)
        poly = self.b.componentwise(Op.MAD, [t, (-2.0,) * n, (3.0,) * n])
        tt = self.b.componentwise(Op.MUL, [t, t])
        return self.b.componentwise(Op.MUL, [tt, poly])

    def _i_fmod(self, e):
        return self.fmod(*self._args(e))

    def _i_ldexp(self, e):
        x, p = self._args(e)
        return self.b.componentwise(Op.MUL, [x, self.b.scalars(Op.EXP, p)])

    def _i_degrees(self, e):
        x = self.num(e.args[0])
        return self.b.componentwise(Op.MUL, [x, (f32(180 / math.pi),) * len(x)])

    def _i_radians(self, e):
        x = self.num(e.args[0])
        return self.b.componentwise(Op.MUL, [x, (f32(math.pi / 180),) * len(x)])

    # ------------------------------------------------------------------ powers and logarithms
    def _i_sqrt(self, e):
        return self.sqrt(self.num(e.args[0]))

    def _i_rsqrt(self, e):
        return self.b.scalars(Op.RSQ, self.num(e.args[0]))

    def _i_exp2(self, e):
        return self.b.scalars(Op.EXP, self.num(e.args[0]))

    def _i_log2(self, e):
        return self.b.scalars(Op.LOG, self.num(e.args[0]))

    def _i_exp(self, e):
        x = self.num(e.args[0])
        return self.b.scalars(Op.EXP, self.b.componentwise(Op.MUL, [x, (LOG2_E,) * len(x)]))

    def _i_log(self, e):
        logs = self.b.scalars(Op.LOG, self.num(e.args[0]))
        return self.b.componentwise(Op.MUL, [logs, (LN_2,) * len(logs)])

    def _i_log10(self, e):
        logs = self.b.scalars(Op.LOG, self.num(e.args[0]))
        return self.b.componentwise(Op.MUL, [logs, (LOG10_2,) * len(logs)])

    def _i_pow(self, e):
        x, y = self._args(e)
        return self.pow(x, self._splat(y, len(x)))

    def _exp_e(self, x: Num) -> Num:
        return self.b.scalars(Op.EXP, self.b.componentwise(Op.MUL, [x, (LOG2_E,) * len(x)]))

    def _i_sinh(self, e):
        x = self.num(e.args[0])
        up, down = self._exp_e(x), self._exp_e(tuple(negate(c) for c in x))
        diff = self.b.componentwise(Op.ADD, [up, tuple(negate(c) for c in down)])
        return self.b.componentwise(Op.MUL, [diff, (0.5,) * len(x)])

    def _i_cosh(self, e):
        x = self.num(e.args[0])
        up, down = self._exp_e(x), self._exp_e(tuple(negate(c) for c in x))
        return self.b.componentwise(Op.MUL, [self.b.componentwise(Op.ADD, [up, down]), (0.5,) * len(x)])

    def _i_tanh(self, e):
        """1 - 2 / (e^2x + 1): no inf / inf for large |x|."""
        x = self.num(e.args[0])
        n = len(x)
        e2 = self._exp_e(self.b.componentwise(Op.ADD, [x, x]))
        r = self.reciprocal(self.b.componentwise(Op.ADD, [e2, (1.0,) * n]))
        return self.b.componentwise(Op.MAD, [r, (-2.0,) * n, (1.0,) * n])

    # ------------------------------------------------------------------ trigonometry
    def _i_sin(self, e):
        return self.sincos(self.num(e.args[0]))[1]

    def _i_cos(self, e):
        return self.sincos(self.num(e.args[0]))[0]

    def _i_tan(self, e):
        cos, sin = self.sincos(self.num(e.args[0]))
        return self.b.componentwise(Op.MUL, [sin, self.reciprocal(cos)])

    def _i_sincos(self, e):
        cos, sin = self.sincos(self.num(e.args[0]))
        self.store(e.args[1], sin)
        self.store(e.args[2], cos)
        return ()

    def _atan_unit(self, t: Num) -> Num:
        """atan on [0, 1]: an odd polynomial of degree 11 (fxc's coefficients)."""
        t2 = self.b.componentwise(Op.MUL, [t, t])
        n = len(t)
        p: Num = (ATAN[0],) * n
        for c in ATAN[1:]:
            p = self.b.componentwise(Op.MAD, [p, t2, (c,) * n])
        return self.b.componentwise(Op.MUL, [p, t])

    def _i_atan(self, e):
        x = self.num(e.args[0])
        n = len(x)
        a = self.absolute(x)
        lo = self.b.componentwise(Op.MIN, [a, (1.0,) * n])
        hi = self.b.componentwise(Op.MAX, [a, (1.0,) * n])
        r = self._atan_unit(self.b.componentwise(Op.MUL, [lo, self.reciprocal(hi)]))
        big = self.compare(">", a, (1.0,) * n)
        r = self.select(big, self.b.componentwise(Op.ADD, [tuple(negate(c) for c in r), (HALF_PI,) * n]), r)
        return self.b.componentwise(Op.CMP, [x, r, tuple(negate(c) for c in r)])

    def _i_atan2(self, e):
        y, x = self._args(e)
        n = len(y)
        ay, ax = self.absolute(y), self.absolute(x)
        lo = self.b.componentwise(Op.MIN, [ay, ax])
        hi = self.b.componentwise(Op.MAX, [ay, ax])
        t = self.b.componentwise(Op.MUL, [lo, self.reciprocal(hi)])
        t = self.select(Cond(tuple(CondComp(c, "eq") for c in hi)), (0.0,) * n, t)  # atan2(0, 0) = 0
        r = self._atan_unit(t)
        steep = self.compare(">", ay, ax)
        r = self.select(steep, self.b.componentwise(Op.ADD, [tuple(negate(c) for c in r), (HALF_PI,) * n]), r)
        left = self.compare("<", x, (0.0,) * n)
        r = self.select(left, self.b.componentwise(Op.ADD, [tuple(negate(c) for c in r), (PI,) * n]), r)
        return self.b.componentwise(Op.CMP, [y, r, tuple(negate(c) for c in r)])

    def _acos(self, x: Num) -> Num:
        n = len(x)
        a = self.absolute(x)
        p: Num = (ACOS[0],) * n
        for c in ACOS[1:]:
            p = self.b.componentwise(Op.MAD, [p, a, (c,) * n])
        root = self.sqrt(self.b.componentwise(Op.ADD, [(1.0,) * n, tuple(negate(c) for c in a)]))
        r = self.b.componentwise(Op.MUL, [p, root])
        return self.b.componentwise(Op.CMP, [x, r, self.b.componentwise(Op.ADD, [(PI,) * n, tuple(negate(c) for c in r)])])

    def _i_acos(self, e):
        return self._acos(self.num(e.args[0]))

    def _i_asin(self, e):
        r = self._acos(self.num(e.args[0]))
        return self.b.componentwise(Op.ADD, [(HALF_PI,) * len(r), tuple(negate(c) for c in r)])

    # ------------------------------------------------------------------ tests
    def _i_isnan(self, e):
        x = self.num(e.args[0])
        n = len(x)
        ge = self.b.componentwise(Op.CMP, [x, (1.0,) * n, (0.0,) * n])  # NaN >= 0 is false
        lt = self.b.componentwise(Op.CMP, [tuple(negate(c) for c in x), (1.0,) * n, (0.0,) * n])
        total = self.b.componentwise(Op.ADD, [ge, lt])
        return Cond(tuple(CondComp(negate(c), "ge") if not is_literal(c) else c == 0 for c in total))

    def _i_isfinite(self, e):
        x = self.num(e.args[0])
        n = len(x)
        room = self.b.componentwise(Op.ADD, [(FLT_MAX,) * n, tuple(negate(c) for c in self.absolute(x))])
        return Cond(tuple(CondComp(c, "ge") for c in room))  # NaN: false, +-inf: false

    def _i_isinf(self, e):
        finite = self._i_isfinite(e)
        nan = self._i_isnan(e)
        return self.cond_and(self.cond_not(finite), self.cond_not(nan))

    def _i_any(self, e):
        v = self.ex(e.args[0])
        if isinstance(v, Cond):
            out = Cond((False,))
            for c in v.comps:
                out = self.cond_or(out, Cond((c,)))
            return out
        d = self.b.dot(v, v)  # >= 0: true when positive
        return Cond((CondComp(negate(d), "lt") if not is_literal(d) else d > 0,))

    def _i_all(self, e):
        v = self.ex(e.args[0])
        c = v if isinstance(v, Cond) else self.number_bool(v)
        out = Cond((True,))
        for x in c.comps:
            out = self.cond_and(out, Cond((x,)))
        return out

    # ------------------------------------------------------------------ vectors
    def _i_dot(self, e):
        a, b = self._args(e)
        return (self.b.dot(a, b),)

    def length(self, v: Num) -> Comp:
        if len(v) == 1:
            return self.absolute(v)[0]
        return self.sqrt((self.b.dot(v, v),))[0]

    def _i_length(self, e):
        return (self.length(self.num(e.args[0])),)

    def _i_distance(self, e):
        a, b = self._args(e)
        return (self.length(self.b.componentwise(Op.ADD, [a, tuple(negate(c) for c in b)])),)

    def _i_normalize(self, e):
        v = self.num(e.args[0])
        if len(v) == 3 and not all(is_literal(c) for c in v):
            return tuple(self.b.fixed(Op.NRM, [v], 3, aligned=True))
        inv = self.b.scalar(Op.RSQ, [self.b.dot(v, v)])
        return self.b.componentwise(Op.MUL, [v, (inv,) * len(v)])

    def _i_cross(self, e):
        a, b = self._args(e)
        yzx = [1, 2, 0]
        zxy = [2, 0, 1]
        t = self.b.componentwise(Op.MUL, [tuple(a[i] for i in zxy), tuple(b[i] for i in yzx)])
        return self.b.componentwise(Op.MAD, [tuple(a[i] for i in yzx), tuple(b[i] for i in zxy),
                                              tuple(negate(c) for c in t)])

    def _i_reflect(self, e):
        i, n = self._args(e)
        d = self.b.dot(n, i)
        s = self.b.componentwise(Op.MUL, [(d,), (-2.0,)])[0]
        return self.b.componentwise(Op.MAD, [n, (s,) * len(n), i])

    def _i_refract(self, e):
        i, n, eta = self._args(e)
        k_len = len(i)
        d = self.b.dot(n, i)
        dd = self.b.componentwise(Op.MAD, [(negate(d),), (d,), (1.0,)])  # 1 - d*d
        ee = self.b.componentwise(Op.MUL, [eta, eta])
        k = self.b.componentwise(Op.MAD, [(negate(ee[0]),), dd, (1.0,)])  # 1 - eta^2 (1 - d^2)
        root = self.sqrt(k)
        scale = self.b.componentwise(Op.MAD, [eta, (d,), root])  # eta * d + sqrt(k)
        r = self.b.componentwise(Op.MUL, [(eta[0],) * k_len, i])
        r = self.b.componentwise(Op.MAD, [(negate(scale[0]),) * k_len, n, r])
        return self.select(Cond((CondComp(k[0], "lt"),) * k_len), (0.0,) * k_len, r)

    def _i_faceforward(self, e):
        n, i, ng = self._args(e)
        d = self.b.dot(i, ng)
        return self.select(Cond((CondComp(d, "lt"),) * len(n)), n, tuple(negate(c) for c in n))

    def _i_lit(self, e):
        n_l, n_h, m = (a[0] for a in self._args(e))
        diffuse = self.b.componentwise(Op.MAX, [(n_l,), (0.0,)])[0]
        spec = self.pow((n_h,), (m,))[0]
        either = self.b.componentwise(Op.MIN, [(n_l,), (n_h,)])[0]  # negative if either is
        spec = self.select(Cond((CondComp(either, "lt"),)), (0.0,), (spec,))[0]
        return (1.0, diffuse, spec, 1.0)

    def _i_D3DCOLORtoUBYTE4(self, e):
        x = self.num(e.args[0])
        scaled = self.b.componentwise(Op.MUL, [tuple(x[i] for i in (2, 1, 0, 3)), (f32(255.001953),) * 4])
        return self.trunc(scaled)

    # ------------------------------------------------------------------ matrices
    def _rows(self, v: Num, t) -> list[Num]:
        rows, cols = shape(t)
        return [tuple(v[r * cols:(r + 1) * cols]) for r in range(rows)]

    def vector_matrix(self, v: Num, m: list[Num]) -> Num:
        """v (n) times m (n rows of k): dot products with the columns, or a mad per row, whichever
        needs fewer gathers (a uniform matrix keeps its columns in registers)."""
        n, k = len(m), len(m[0])
        cols = [tuple(m[i][j] for i in range(n)) for j in range(k)]
        if _gathers(cols) <= _gathers(m) or n == 1:
            if n == 1:
                return self.b.componentwise(Op.MUL, [(v[0],) * k, m[0]])
            return tuple(self.b.dot(v, c) for c in cols)
        acc = self.b.componentwise(Op.MUL, [(v[0],) * k, m[0]])
        for i in range(1, n):
            acc = self.b.componentwise(Op.MAD, [(v[i],) * k, m[i], acc])
        return acc

    def _i_mul(self, e):
        ta, tb = e.args[0].type, e.args[1].type
        a, b = self._args(e)
        if isinstance(ta, ScalarType) or isinstance(tb, ScalarType) or len(a) == 1 or len(b) == 1:
            n = max(len(a), len(b))
            return self.b.componentwise(Op.MUL, [self._splat(a, n), self._splat(b, n)])
        if isinstance(ta, VectorType) and isinstance(tb, VectorType):
            return (self.b.dot(a, b),)
        if isinstance(ta, VectorType):
            return self.vector_matrix(a, self._rows(b, tb))
        a_rows = self._rows(a, ta)
        if isinstance(tb, VectorType):  # M v: row i dot v
            transposed = [tuple(r[j] for r in a_rows) for j in range(len(a_rows[0]))]
            return self.vector_matrix(b, transposed)
        b_rows = self._rows(b, tb)
        out: list[Comp] = []
        for row in a_rows:
            out.extend(self.vector_matrix(row, b_rows))
        return tuple(out)

    def _i_transpose(self, e):
        v = self.ex(e.args[0])
        t = e.args[0].type
        rows, cols = shape(t)
        comps = v.comps if isinstance(v, Cond) else v
        out = tuple(comps[r * cols + c] for c in range(cols) for r in range(rows))
        return Cond(out) if isinstance(v, Cond) else out

    def _i_determinant(self, e):
        t = e.args[0].type
        assert isinstance(t, MatrixType)
        rows = self._rows(self.num(e.args[0]), t)
        return (self._det(rows),)

    def _det(self, m: list[Num]) -> Comp:
        n = len(m)
        if n == 1:
            return m[0][0]
        if n == 2:
            t = self.b.componentwise(Op.MUL, [(m[0][1],), (m[1][0],)])[0]
            return self.b.componentwise(Op.MAD, [(m[0][0],), (m[1][1],), (negate(t),)])[0]
        total: Comp = 0.0
        for j in range(n):
            minor = [tuple(r[k] for k in range(n) if k != j) for r in m[1:]]
            term = self._det(minor)
            factor = m[0][j] if j % 2 == 0 else negate(m[0][j])
            total = self.b.componentwise(Op.MAD, [(factor,), (term,), (total,)])[0]
        return total

    # ------------------------------------------------------------------ outputs through arguments
    def _i_modf(self, e):
        x = self.num(e.args[0])
        whole = self.trunc(x)
        self.store(e.args[1], whole)
        return self.b.componentwise(Op.ADD, [x, tuple(negate(c) for c in whole)])

    def _i_frexp(self, e):
        x = self.num(e.args[0])
        n = len(x)
        exponent = self.b.componentwise(Op.ADD, [self.floor(self.b.scalars(Op.LOG, x)), (1.0,) * n])
        zero = Cond(tuple(CondComp(c, "eq") for c in x))
        exponent = self.select(zero, (0.0,) * n, exponent)
        scale = self.b.scalars(Op.EXP, tuple(negate(c) for c in exponent))
        self.store(e.args[1], exponent)
        return self.b.componentwise(Op.MUL, [x, scale])

    # ------------------------------------------------------------------ derivatives, clip
    def _i_ddx(self, e):
        return self._cw(Op.DSX, e)

    def _i_ddy(self, e):
        return self._cw(Op.DSY, e)

    def _i_fwidth(self, e):
        x = self.num(e.args[0])
        dx = self.b.componentwise(Op.DSX, [x])
        dy = self.b.componentwise(Op.DSY, [x])
        return self.b.componentwise(Op.ADD, [self.absolute(dx), self.absolute(dy)])

    def _i_clip(self, e):
        self.kill(self.num(e.args[0]))
        return ()

    # ------------------------------------------------------------------ textures
    def texture(self, e: ir.IntrinsicCall) -> Num:
        name = e.name
        for prefix, named in _TEXTURES:
            if name.startswith(prefix):
                variant, dim = name[len(prefix):], named  # tex2D's 2D unless the sampler says more
                break
        else:
            raise self.error("X4532", f"cannot map expression to pixel shader instruction set ('{name}')", e.span)
        sampler = self.ex(e.args[0])
        if not isinstance(sampler, Fixed):
            raise self.error("X3512", "sampler array index must be a literal expression", e.span)
        declared = e.args[0].type
        if isinstance(declared, SamplerType) and declared.dim is not SamplerDim.GENERIC:
            dim = declared.dim
        self.samplers.setdefault(sampler.number, dim)
        coords = [self.num(a) for a in e.args[1:]]
        n = 3 if dim in (SamplerDim.D3, SamplerDim.CUBE) else 2
        c = list(coords[0])
        if dim is SamplerDim.D1:  # a WPF input is a 2D image: a 1D read is along its middle row
            c = [c[0], 0.5, 0.0, c[3]] if len(c) == 4 else [c[0], 0.5]
        controls = 0
        op = Op.TEX
        read = tuple(range(n))
        if variant in ("proj", "bias", "lod"):
            c = c[:n] + [c[-1]] * (3 - n) + [c[-1]]
            read = read + (3,)
            if variant == "proj":
                controls = bc.TEXLD_PROJECT
            elif variant == "bias":
                controls = bc.TEXLD_BIAS
            else:
                op = Op.TEXLDL
        else:
            c = c[:n]
        c = self._plain(c)
        # a sampler's four components, made once: every read of it files them in its CSE key, and
        # new ones would hash their register (a Python call) again each time
        sampler_comps = self.sampler_comps.get(sampler)
        if sampler_comps is None:
            sampler_comps = self.sampler_comps[sampler] = tuple([RegComp(sampler, k) for k in range(4)])
        cols: list = [c, sampler_comps]
        if variant == "grad" or (variant == "" and len(coords) == 3):
            op = Op.TEXLDD
            cols += [self._plain(list(coords[1])[:n]), self._plain(list(coords[2])[:n])]
        identity = (0,) if not self.b.sm3 else ()
        return tuple(self.b.fixed(op, cols, 4, controls=controls, identity=identity, aligned=True, read=read))

    def _plain(self, comps: list[Comp]) -> list[Comp]:
        """Texture coordinates take no source modifiers: negated parts are computed first."""
        for x in comps:  # (a loop, not any() of a generator: most coordinates have no modifier)
            if isinstance(x, RegComp) and (x.neg or x.abs):
                reg = self.b.gather(comps, aligned=True)
                return [RegComp(reg, k) for k in range(len(comps))]
        return comps


@functools.cache
def _intrinsic_methods(cls: type) -> dict[str, Callable]:
    """Intrinsic name -> the (unbound) method `_i_<name>` that lowers it: found once per class, not
    by building and looking up the name at every call."""
    return {name[3:]: getattr(cls, name) for name in dir(cls) if name.startswith("_i_")}


def _gathers(vectors: list[Num]) -> int:
    """How many of these vectors are not readable as one swizzled register (or literal)."""
    count = 0
    for v in vectors:
        kinds = {"lit" if is_literal(c) else (c.reg, c.neg, c.abs) for c in v}
        count += len(kinds) > 1
    return count
