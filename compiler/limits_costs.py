"""What each HLSL intrinsic costs in D3D9 instruction slots, as fxc expands it.

The numbers are the slot counts of the D3D9 ps_2_0/ps_3_0 instruction tables (add, mul, mad,
dp3, dp4, cmp, min, max, frc, rcp, rsq, exp, log, mov: 1; dp2add, lrp, crs: 2; nrm, pow: 3;
sincos: 8; in ps_3_0 dsx/dsy: 2) applied to fxc's usual expansion of each intrinsic. The
vector instructions do a whole float4 in one slot; rcp, rsq, exp, log and sincos are scalar and
take one instruction per component. docs/limits.md gives the reasoning for every line.

`intrinsic_slots(name, n, sm, ...)` is the arithmetic cost of one call on values of `n`
components per register row (the caller multiplies by the rows of a matrix argument).
Texture reads are counted by the estimator itself (one texture slot each).
"""

from __future__ import annotations

from collections.abc import Callable

# cost(n components, shader model) -> arithmetic slots, for component-wise intrinsics
Cost = Callable[[int, int], int]


def dot_slots(n: int) -> int:
    """dot of two n-vectors: mul for scalars, dp2add (2 slots) for pairs, dp3/dp4 otherwise."""
    return 1 if n == 1 else 2 if n == 2 else 1


def _sin(n: int, sm: int) -> int:
    # range reduction (mad, frc, mad: vector) then one 8-slot sincos per component
    return 3 + 8 * n


_TABLE: dict[str, Cost] = {
    "abs": lambda n, sm: 1 if sm < 3 else 0,  # ps_3_0 has the _abs source modifier
    "min": lambda n, sm: 1,
    "max": lambda n, sm: 1,
    "clamp": lambda n, sm: 2,  # max then min
    "lerp": lambda n, sm: 2,  # add + mad (lrp is 2 slots too)
    "step": lambda n, sm: 2,  # add + cmp
    "frac": lambda n, sm: 1,  # frc
    "floor": lambda n, sm: 2,  # frc, add
    "ceil": lambda n, sm: 2,  # frc of -x, add
    "round": lambda n, sm: 3,  # add 0.5, frc, add
    "trunc": lambda n, sm: 4,  # frc, add, cmp, add (toward zero for negatives)
    "sqrt": lambda n, sm: 2 * n,  # rsq + rcp per component
    "rsqrt": lambda n, sm: n,
    "exp2": lambda n, sm: n,
    "log2": lambda n, sm: n,
    "exp": lambda n, sm: n + 1,  # mul by log2(e), exp per component
    "log": lambda n, sm: n + 1,
    "log10": lambda n, sm: n + 1,
    "pow": lambda n, sm: 2 * n + 1,  # log per component, mul, exp per component (scalar: pow's 3)
    "sin": _sin,
    "cos": _sin,
    "sincos": _sin,
    "tan": lambda n, sm: _sin(n, sm) + n + 1,  # sincos, rcp per component, mul
    "asin": lambda n, sm: 8 + 2 * n,  # polynomial (mad chain) times sqrt(1 - |x|), sign fix-up
    "acos": lambda n, sm: 7 + 2 * n,
    "atan": lambda n, sm: 12 + n,  # |x| and 1/|x| folded into [0, 1], polynomial, fix-ups
    "atan2": lambda n, sm: 14 + n,  # min/max ratio (one rcp per component), polynomial, quadrants
    "sinh": lambda n, sm: 2 + 2 * n,  # two exps
    "cosh": lambda n, sm: 2 + 2 * n,
    "tanh": lambda n, sm: 3 + 3 * n,  # two exps and a division
    "degrees": lambda n, sm: 1,
    "radians": lambda n, sm: 1,
    "sign": lambda n, sm: 2,  # cmp, cmp
    "any": lambda n, sm: 2,  # dp with ones, cmp
    "all": lambda n, sm: n,  # cmp, then a mul per component
    "isnan": lambda n, sm: 3,
    "isinf": lambda n, sm: 3,
    "isfinite": lambda n, sm: 3,
    "modf": lambda n, sm: 3,  # frc, add, sign fix-up
    "frexp": lambda n, sm: 4 + 2 * n,  # log, floor, exp per component
    "ldexp": lambda n, sm: n + 1,  # exp per component, mul
    "fmod": lambda n, sm: n + 5,  # rcp per component, mul, abs, frc, cmp, mul
    "smoothstep": lambda n, sm: 5 + n,  # add, add, rcp per component, mul_sat, mad, mul, mul
    "cross": lambda n, sm: 2,  # crs (mul + mad)
    "lit": lambda n, sm: 6,
    "D3DCOLORtoUBYTE4": lambda n, sm: 3,
    "transpose": lambda n, sm: 0,
    "ddx": lambda n, sm: 2,  # dsx
    "ddy": lambda n, sm: 2,  # dsy
    "fwidth": lambda n, sm: 5 if sm >= 3 else 6,  # dsx, dsy, add of their absolute values
    "clip": lambda n, sm: 0,  # texkill: a texture slot, counted by the estimator
}


def intrinsic_slots(name: str, n: int, sm: int) -> int:
    """Arithmetic slots of a component-wise intrinsic on `n` components (unknown names: n)."""
    cost = _TABLE.get(name)
    return cost(n, sm) if cost is not None else n


def vector_slots(name: str, n: int) -> int:
    """Intrinsics over whole vectors: the argument has `n` components."""
    d = dot_slots(n)
    if name == "dot":
        return d
    if name == "length":
        return 1 if n == 1 else d + 2  # dp, rsq, rcp
    if name == "distance":
        return 1 + (1 if n == 1 else d + 2)  # add, then length
    if name == "normalize":
        return 2 if n == 1 else 3 if n in (3, 4) else d + 2  # nrm / dp, rsq, mul
    if name == "reflect":
        return d + 2  # dp, add (2 * dot), mad
    if name == "refract":
        return d + 9
    if name == "faceforward":
        return d + 1  # dp, cmp
    return n


def determinant_slots(size: int) -> int:
    return {1: 0, 2: 2, 3: 4, 4: 12}.get(size, 12)


def pow_slots(exponent: float | None, n: int) -> int:
    """pow with a literal exponent that fxc turns into multiplies; else its exp/log expansion."""
    if exponent is not None:
        small = {1.0: 0, 2.0: 1, 3.0: 2, 4.0: 2, 0.5: 2 * n}
        if exponent in small:
            return small[exponent]
    return 2 * n + 1


VECTOR_INTRINSICS = frozenset({"dot", "length", "distance", "normalize", "reflect", "refract", "faceforward"})
