"""GLSL helper functions the back end emits when a translation needs an argument twice.

Each helper is generated for one GLSL type (GLSL overloads them by argument type). They keep
fxc's semantics where GLSL's built-ins differ:
- `shz_fmod(a, b)` = a - b * trunc(a / b): the sign of a (GLSL `mod` floors);
- `shz_idiv`/`shz_imod`: integer division truncating toward zero and a remainder with the
  dividend's sign (GLSL leaves `%` undefined for negative operands);
- `shz_smoothstep`: HLSL's formula, defined (a step) when both edges are equal;
- `shz_round_away`: round half away from zero. D3D9 has no round instruction; we pick the
  rounding of D3D9-era reference rasterisers (and of C's `round`): 0.5 -> 1, -0.5 -> -1, 2.5 -> 3.
"""

from __future__ import annotations

from collections.abc import Callable


def _zero(t: str) -> str:
    return f"{t}(0)" if t != "float" else "0.0"


def _eq_zero(t: str, x: str) -> str:
    return f"({x} == 0.0)" if t == "float" else f"equal({x}, {_zero(t)})"


def _size(t: str) -> int:
    return int(t[-1]) if t[-1].isdigit() else 1


def fmod(t: str) -> str:
    return f"{t} shz_fmod({t} a, {t} b) {{ return a - b * trunc(a / b); }}"


def idiv(t: str) -> str:
    # |a| / |b| truncates toward zero for non-negative operands on every implementation.
    return f"{t} shz_idiv({t} a, {t} b) {{ return (abs(a) / abs(b)) * (sign(a) * sign(b)); }}"


def imod(t: str) -> str:
    return f"{t} shz_imod({t} a, {t} b) {{ return a - b * shz_idiv(a, b); }}"


def smoothstep(t: str) -> str:
    # HLSL's definition, t = saturate((x - a) / (b - a)); GLSL's smoothstep is undefined for
    # a >= b. With a == b HLSL's t is a step: +inf -> 1, -inf -> 0, 0/0 = NaN saturates to 0.
    # That case is selected explicitly: llvmpipe's division by an exact zero is not IEEE's.
    gt = "x > a" if t == "float" else "greaterThan(x, a)"
    return (
        f"{t} shz_smoothstep({t} a, {t} b, {t} x) {{ {t} d = b - a; "
        f"{t} t = mix(clamp((x - a) / d, 0.0, 1.0), {t}({gt}), {_eq_zero(t, 'd')}); "
        "return t * t * (3.0 - 2.0 * t); }"
    )


def round_away(t: str) -> str:
    return f"{t} shz_round_away({t} x) {{ return sign(x) * floor(abs(x) + 0.5); }}"


def clip(t: str) -> str:
    test = "x < 0.0" if t == "float" else f"any(lessThan(x, {_zero(t)}))"
    return f"void shz_clip({t} x) {{ if ({test}) discard; }}"


def sincos(t: str) -> str:
    return f"void shz_sincos({t} x, out {t} s, out {t} c) {{ s = sin(x); c = cos(x); }}"


def frexp(t: str) -> str:
    # GLSL 330 has no frexp. The mantissa is in [0.5, 1) with the sign of x; frexp(0) = (0, 0).
    return (
        f"{t} shz_frexp({t} x, out {t} e) {{ "
        f"e = mix(floor(log2(abs(x))) + 1.0, {_zero(t)}, {_eq_zero(t, 'x')}); "
        f"return x * exp2(-e); }}"
    )


def lit(_t: str) -> str:
    return (
        "vec4 shz_lit(float n_dot_l, float n_dot_h, float m) { return vec4(1.0, max(n_dot_l, 0.0), "
        "(n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : exp2(m * log2(abs(n_dot_h))), 1.0); }"
    )


def dst(_t: str) -> str:
    return "vec4 shz_dst(vec4 a, vec4 b) { return vec4(1.0, a.y * b.y, a.z, b.w); }"


def and_(t: str) -> str:
    body = "a && b" if t == "bool" else f"{t}({_int_vec(t)}(a) & {_int_vec(t)}(b))"
    return f"{t} shz_and({t} a, {t} b) {{ return {body}; }}"


def or_(t: str) -> str:
    body = "a || b" if t == "bool" else f"{t}({_int_vec(t)}(a) | {_int_vec(t)}(b))"
    return f"{t} shz_or({t} a, {t} b) {{ return {body}; }}"


def _int_vec(t: str) -> str:
    return "i" + t[1:] if t.startswith("bvec") else "int"


def select_scalar(t: str) -> str:
    """`c ? a : b` with all three evaluated (function arguments always are)."""
    decl_t, dims = _split_array(t)
    return f"{decl_t}{dims} shz_sel(bool c, {decl_t} a{dims}, {decl_t} b{dims}) {{ return c ? a : b; }}"


def select_vector(t: str) -> str:
    """Per-component select for int, uint and bool vectors (GLSL 330's mix takes floats only)."""
    n = _size(t)
    parts = ", ".join(f"c.{'xyzw'[i]} ? a.{'xyzw'[i]} : b.{'xyzw'[i]}" for i in range(n))
    return f"{t} shz_sel(bvec{n} c, {t} a, {t} b) {{ return {t}({parts}); }}"


def _split_array(t: str) -> tuple[str, str]:
    if t.endswith("]"):
        base, _, dims = t.partition("[")
        return base, "[" + dims
    return t, ""


HELPERS: dict[str, Callable[[str], str]] = {
    "shz_fmod": fmod,
    "shz_idiv": idiv,
    "shz_imod": imod,
    "shz_round_away": round_away,
    "shz_smoothstep": smoothstep,
    "shz_clip": clip,
    "shz_sincos": sincos,
    "shz_frexp": frexp,
    "shz_lit": lit,
    "shz_dst": dst,
    "shz_and": and_,
    "shz_or": or_,
    "shz_sel": select_scalar,
    "shz_selv": select_vector,
}

# Helpers whose text calls another helper of the same type.
DEPENDS: dict[str, str] = {"shz_imod": "shz_idiv"}
