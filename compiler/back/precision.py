"""The float formats a pixel shader may compute in, and numpy rounding to each of them.

D3D9 promises little about pixel-shader precision: ps_2_0 guarantees at least fp24 (ATI R300:
16-bit mantissa, 7-bit exponent, no denormals), `half` and the `_pp` modifier allow IEEE fp16
(10-bit mantissa, 5-bit exponent, gradual underflow), later hardware computes in fp32. The GLSL
back end renders an effect with every float intermediate rounded to one of these formats
(`glsl_helpers.rounding`); `quantize` is the same rounding in numpy, for its tests and for the
numpy reference back end.

All formats are IEEE-like: exponent bias 2^(e-1) - 1, the top exponent reserved for inf/NaN, so
the largest finite value is (2 - 2^-m) * 2^bias and the smallest normal 2^(1 - bias). Rounding is
to nearest, ties to even, as if the exponent were unbounded; a result above the largest finite
value is ±inf, one below the smallest normal is ±0 without denormals (tininess after rounding).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FloatFormat:
    name: str
    mantissa_bits: int  # stored fraction bits (the leading 1 is implicit)
    exponent_bits: int
    denormals: bool  # gradual underflow below the smallest normal; else flush to ±0

    @property
    def bias(self) -> int:
        return 2 ** (self.exponent_bits - 1) - 1

    @property
    def min_exponent(self) -> int:
        """The exponent of the smallest normal value."""
        return 1 - self.bias

    @property
    def max_finite(self) -> float:
        return (2.0 - 2.0**-self.mantissa_bits) * 2.0**self.bias

    @property
    def min_normal(self) -> float:
        return 2.0**self.min_exponent


FP32 = FloatFormat("fp32", 23, 8, True)
FP24 = FloatFormat("fp24", 16, 7, False)  # ps_2_0's minimum (ATI R300)
FP16 = FloatFormat("fp16", 10, 5, True)  # IEEE half: `half` and `_pp` on D3D9 hardware
FORMATS: dict[str, FloatFormat] = {f.name: f for f in (FP32, FP24, FP16)}


def quantize(x: np.ndarray | float, fmt: FloatFormat) -> np.ndarray:
    """x rounded to `fmt` (to nearest, ties to even), as float64; inf and NaN are kept.

    Exact for every float64 input: scaling by powers of two and `rint` (which rounds half to
    even) never round in float64 for these formats.
    """
    with np.errstate(invalid="ignore"):  # a signalling NaN stays a NaN
        x = np.asarray(x, dtype=np.float64)
    finite = np.isfinite(x)
    safe = np.where(finite, x, 0.0)
    _, e = np.frexp(safe)  # safe = m * 2^e with 0.5 <= |m| < 1: the leading bit has weight 2^(e-1)
    lead = e - 1
    if fmt.denormals:
        lead = np.maximum(lead, fmt.min_exponent)  # below the normals the step stays 2^(min - m)
    step = lead - fmt.mantissa_bits
    q = np.ldexp(np.rint(np.ldexp(safe, -step)), step)
    q = np.where(np.abs(q) > fmt.max_finite, np.copysign(np.inf, safe), q)
    if not fmt.denormals:
        q = np.where(np.abs(q) < fmt.min_normal, np.copysign(0.0, safe), q)
    return np.where(finite, q, x)


def quantize_scalar(x: float, fmt: FloatFormat) -> float:
    return float(quantize(x, fmt))


__all__ = ["FORMATS", "FP16", "FP24", "FP32", "FloatFormat", "quantize", "quantize_scalar"]
