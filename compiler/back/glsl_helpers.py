"""GLSL helper functions the back end emits when a translation needs an argument twice.

Each helper is generated for one GLSL type (GLSL overloads them by argument type). They keep
fxc's semantics where GLSL's built-ins differ:
- `shz_fmod(a, b)` = a - b * trunc(a / b): the sign of a (GLSL `mod` floors);
- `shz_idiv`/`shz_imod`: integer division truncating toward zero and a remainder with the
  dividend's sign (GLSL leaves `%` undefined for negative operands);
- `shz_smoothstep`: HLSL's formula, defined (a step) when both edges are equal;
- `shz_round_away`: round half away from zero. D3D9 has no round instruction; we pick the
  rounding of D3D9-era reference rasterisers (and of C's `round`): 0.5 -> 1, -0.5 -> -1, 2.5 -> 3.

In the reduced precision modes (fp16, fp24) `shz_round` (see `rounding`) rounds a float value to
the format; the helpers of `ROUNDED` then take a rounder `r` and round their own intermediates
(a hardware shader computes them as separate instructions). The default `r` leaves the text as
it is, so fp32 helpers are exactly the plain ones.
"""

from __future__ import annotations

import struct
from collections.abc import Callable

from .precision import FloatFormat

Rounder = Callable[[str], str]


def _exact(text: str) -> str:
    return text


def _zero(t: str) -> str:
    return f"{t}(0)" if t != "float" else "0.0"


def _eq_zero(t: str, x: str) -> str:
    return f"({x} == 0.0)" if t == "float" else f"equal({x}, {_zero(t)})"


def _size(t: str) -> int:
    return int(t[-1]) if t[-1].isdigit() else 1


def fmod(t: str, r: Rounder = _exact) -> str:
    quotient = r("a / b")
    return f"{t} shz_fmod({t} a, {t} b) {{ return a - {r(f'b * trunc({quotient})')}; }}"


def idiv(t: str) -> str:
    # |a| / |b| truncates toward zero for non-negative operands on every implementation.
    return f"{t} shz_idiv({t} a, {t} b) {{ return (abs(a) / abs(b)) * (sign(a) * sign(b)); }}"


def imod(t: str) -> str:
    return f"{t} shz_imod({t} a, {t} b) {{ return a - b * shz_idiv(a, b); }}"


def smoothstep(t: str, r: Rounder = _exact) -> str:
    # HLSL's definition, t = saturate((x - a) / (b - a)); GLSL's smoothstep is undefined for
    # a >= b. With a == b HLSL's t is a step: +inf -> 1, -inf -> 0, 0/0 = NaN saturates to 0.
    # That case is selected explicitly: llvmpipe's division by an exact zero is not IEEE's.
    gt = "x > a" if t == "float" else "greaterThan(x, a)"
    offset, twice = r("(x - a)"), r("2.0 * t")
    return (
        f"{t} shz_smoothstep({t} a, {t} b, {t} x) {{ {t} d = {r('b - a')}; "
        f"{t} t = mix(clamp({r(f'{offset} / d')}, 0.0, 1.0), {t}({gt}), {_eq_zero(t, 'd')}); "
        f"return {r('t * t')} * ({r(f'3.0 - {twice}')}); }}"
    )


def round_away(t: str, r: Rounder = _exact) -> str:
    return f"{t} shz_round_away({t} x) {{ return sign(x) * floor({r('abs(x) + 0.5')}); }}"


def clip(t: str) -> str:
    test = "x < 0.0" if t == "float" else f"any(lessThan(x, {_zero(t)}))"
    return f"void shz_clip({t} x) {{ if ({test}) discard; }}"


def sincos(t: str, r: Rounder = _exact) -> str:
    # The outputs are stored straight into the caller's variables: they are rounded here.
    return f"void shz_sincos({t} x, out {t} s, out {t} c) {{ s = {r('sin(x)')}; c = {r('cos(x)')}; }}"


def frexp(t: str) -> str:
    # GLSL 330 has no frexp. The mantissa is in [0.5, 1) with the sign of x; frexp(0) = (0, 0).
    return (
        f"{t} shz_frexp({t} x, out {t} e) {{ "
        f"e = mix(floor(log2(abs(x))) + 1.0, {_zero(t)}, {_eq_zero(t, 'x')}); "
        f"return x * exp2(-e); }}"
    )


def lit(_t: str, r: Rounder = _exact) -> str:
    log = r("log2(abs(n_dot_h))")
    specular = f"exp2({r(f'm * {log}')})"
    return (
        "vec4 shz_lit(float n_dot_l, float n_dot_h, float m) { return vec4(1.0, max(n_dot_l, 0.0), "
        f"(n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : {specular}, 1.0); }}"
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

# Helpers with float intermediates: in reduced precision they take a rounder, which rounds values
# of this GLSL type (None: the helper's own type).
ROUNDED: dict[str, str | None] = {
    "shz_fmod": None,
    "shz_smoothstep": None,
    "shz_round_away": None,
    "shz_sincos": None,
    "shz_lit": "float",
}


# --------------------------------------------------------------------------- precision
def _bits(x: float) -> int:
    return struct.unpack("<I", struct.pack("<f", x))[0]


def rounding(t: str, fmt: FloatFormat) -> str:
    """`shz_round` for GLSL type t (float, vecN, matRxC): each component rounded to `fmt`.

    Vectors and matrices round component by component through the scalar function (and matrix
    columns through the vector one): `rounding_depends` says which must be emitted first.
    """
    if t == "float":
        return _round_scalar(fmt)
    if t.startswith("vec"):
        parts = ", ".join(f"shz_round(x.{'xyzw'[i]})" for i in range(_size(t)))
        return f"{t} shz_round({t} x) {{ return {t}({parts}); }}"
    columns = int(t[3])
    parts = ", ".join(f"shz_round(x[{i}])" for i in range(columns))
    return f"{t} shz_round({t} x) {{ return {t}({parts}); }}"


def rounding_depends(t: str) -> str | None:
    """The shz_round overload the one for t calls (a matrix its column's, a vector the scalar's)."""
    if t == "float":
        return None
    if t.startswith("vec"):
        return "float"
    rows = t[5] if "x" in t else t[3]
    return f"vec{rows}"


def _round_scalar(fmt: FloatFormat) -> str:
    """Round to nearest even on the float32 bits, then the format's range.

    Normal results: add half an ulp of the target (minus one, plus the kept lowest bit, so that
    ties go to even) and clear the dropped bits; a carry rolls into the exponent as it should.
    Above the largest finite value: inf. Below the smallest normal: zero (fp24, no denormals), or
    a multiple of the smallest denormal (fp16): |x| scaled to units of that step (exact: a power
    of two), `roundEven` (exact, ties to even, by definition) and scaled back (exact again).
    Selects rather than branches: measured faster on NVIDIA and the same on llvmpipe.
    """
    drop = 23 - fmt.mantissa_bits
    half = (1 << (drop - 1)) - 1
    mask = 0xFFFFFFFF & ~((1 << drop) - 1)
    lines = [
        f"float shz_round(float x) {{  // {fmt.name}: {fmt.mantissa_bits}-bit mantissa, {fmt.exponent_bits}-bit exponent",
        "    uint b = floatBitsToUint(x);",
        "    uint a = b & 0x7fffffffu;",
        f"    uint r = (a + 0x{half:x}u + ((a >> {drop}u) & 1u)) & 0x{mask:08x}u;  // to nearest, ties to even",
        f"    r = r > 0x{_bits(fmt.max_finite):08x}u ? 0x7f800000u : r;  // overflow: inf",
    ]
    if fmt.denormals:
        step_exp = fmt.min_exponent - fmt.mantissa_bits  # the smallest denormal is 2^step_exp
        up, down = _bits(2.0**-step_exp), _bits(2.0**step_exp)
        denormal = f"roundEven(uintBitsToFloat(a) * uintBitsToFloat(0x{up:08x}u)) * uintBitsToFloat(0x{down:08x}u)"
        lines.append(f"    // below the smallest normal: a multiple of 2^{step_exp}")
        lines.append(f"    r = a < 0x{_bits(fmt.min_normal):08x}u ? floatBitsToUint({denormal}) : r;")
    else:
        lines.append(f"    r = r < 0x{_bits(fmt.min_normal):08x}u ? 0u : r;  // below the smallest normal: zero")
    lines += [
        "    r = a >= 0x7f800000u ? a : r;  // inf and NaN are kept",
        "    return uintBitsToFloat((b & 0x80000000u) | r);",
        "}",
    ]
    return "\n".join(lines)
